// The calibration routine against the plant, in-process and through the firmware's raw PWM mode
// and encoder telemetry, as mbot_calibrate runs it over the serial bridge.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "firmware/control/calibration_routine.hpp"
#include "firmware/control/firmware.hpp"
#include "firmware/plant/plant.hpp"

using namespace botlab::firmware;
using namespace botlab::plant;

namespace {
struct Result {
  CalibrationRoutine routine;
  CalibrationRecord record;
};

Result calibrate(const PlantParams& pp, const CalibrationRecord& board, uint64_t seed) {
  Plant plant(pp, seed);
  Firmware fw(FirmwareParams{}, Geometry{}, board);
  CalibrationRoutine routine;
  mbot_lcm_msgs::timestamp_t ts;
  ts.utime = 1'700'000'000'000'000;
  fw.on_timesync(ts);
  const double dt = 1.0 / 220.0;
  for (int i = 0; i < 220 * 120 && !routine.finished(); ++i) {
    if (i % 110 == 0) {
      ts.utime += 500'000;
      fw.on_timesync(ts);
    }
    plant.advance(dt);
    plant.set_duty(fw.step(plant.hardware_inputs(), dt).duty);
    const Telemetry& t = fw.telemetry();
    CalibrationSample s;
    s.utime = t.encoders.utime;
    s.ticks = {t.encoders.ticks[0], t.encoders.ticks[1]};
    s.gyro_z = t.imu.gyro[2];
    routine.update(s);
    mbot_lcm_msgs::mbot_motor_pwm_t cmd{};
    const auto pwm = routine.pwm();
    for (int k = 0; k < 3; ++k) cmd.pwm[k] = pwm[static_cast<std::size_t>(k)];
    fw.on_pwm_command(cmd);
  }
  return Result{routine, routine.result(board)};
}

void expect_within(double fitted, double truth, double rel, const char* what) {
  EXPECT_NEAR(fitted, truth, rel * std::abs(truth)) << what;
  std::printf("[ figures ] %-16s true %.4f fitted %.4f (error %+.2f%%)\n", what, truth, fitted,
              100.0 * (fitted - truth) / truth);
}
}  // namespace

TEST(CalibrationRoutine, RecoversThePlantSlopesWithin3Percent) {
  PlantParams pp;
  const Result r = calibrate(pp, table2_calibration(), 5);
  ASSERT_FALSE(r.routine.failed()) << r.routine.error();
  ASSERT_TRUE(r.routine.finished());
  EXPECT_EQ(validate(r.record), "");
  EXPECT_EQ(r.record.motor_polarity[0], 1);
  EXPECT_EQ(r.record.motor_polarity[1], 1);
  EXPECT_EQ(r.record.encoder_polarity[0], 1);
  EXPECT_EQ(r.record.encoder_polarity[1], 1);
  expect_within(r.record.slope_pos[0], pp.left_slope_pos, 0.03, "left slope_pos");
  expect_within(r.record.slope_pos[1], pp.right_slope_pos, 0.03, "right slope_pos");
  expect_within(r.record.slope_neg[0], pp.left_slope_neg, 0.03, "left slope_neg");
  expect_within(r.record.slope_neg[1], pp.right_slope_neg, 0.03, "right slope_neg");
  expect_within(r.record.itrcpt_pos[0], pp.left_itrcpt_pos, 0.10, "left itrcpt_pos");
  expect_within(r.record.itrcpt_neg[1], pp.right_itrcpt_neg, 0.10, "right itrcpt_neg");
  for (int w = 0; w < 2; ++w)
    for (int d = 0; d < 2; ++d) EXPECT_GE(r.routine.fit(w, d).points, 15u);
}

TEST(CalibrationRoutine, FindsSwappedMotorLeadsAndEncoderChannels) {
  PlantParams pp;
  pp.left_motor_wiring = -1;
  pp.right_encoder_wiring = -1;
  pp.right_slope_pos = 0.08;  // a different motor
  const Result r = calibrate(pp, table2_calibration(), 6);
  ASSERT_FALSE(r.routine.failed()) << r.routine.error();
  EXPECT_EQ(r.record.motor_polarity[0], -1);
  EXPECT_EQ(r.record.motor_polarity[1], 1);
  EXPECT_EQ(r.record.encoder_polarity[0], 1);
  EXPECT_EQ(r.record.encoder_polarity[1], -1);
  // Corrected for the swapped leads, positive duty again turns the motor its positive way.
  expect_within(r.record.slope_pos[0], pp.left_slope_pos, 0.03, "left (swapped) pos");
  expect_within(r.record.slope_neg[0], pp.left_slope_neg, 0.03, "left (swapped) neg");
  expect_within(r.record.slope_pos[1], 0.08, 0.03, "right slope_pos");
  EXPECT_EQ(validate(r.record), "");
}

TEST(CalibrationRoutine, FailsClearlyWhenAMotorDoesNotTurnTheRobot) {
  PlantParams pp;
  pp.left_itrcpt_pos = 0.9;  // seized motor: breakaway above the test duty
  pp.left_itrcpt_neg = -0.9;
  const Result r = calibrate(pp, table2_calibration(), 7);
  ASSERT_TRUE(r.routine.failed());
  EXPECT_NE(r.routine.error().find("left motor"), std::string::npos) << r.routine.error();
}
