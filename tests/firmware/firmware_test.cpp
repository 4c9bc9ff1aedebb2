#include <gtest/gtest.h>

#include <cmath>

#include "firmware/control/firmware.hpp"

using namespace botlab::firmware;
namespace msgs = mbot_lcm_msgs;

namespace {
constexpr double kDt = 1.0 / 220.0;

msgs::timestamp_t timesync(int64_t utime) {
  msgs::timestamp_t t;
  t.utime = utime;
  return t;
}
msgs::twist2D_t twist(float vx, float wz) {
  msgs::twist2D_t t{};
  t.vx = vx;
  t.wz = wz;
  return t;
}
msgs::mbot_motor_pwm_t pwm(float l, float r) {
  msgs::mbot_motor_pwm_t p{};
  p.pwm[0] = l;
  p.pwm[1] = r;
  return p;
}

struct Rig {
  Firmware fw{FirmwareParams{}, Geometry{}, table2_calibration()};
  HardwareInputs in;
  HardwareOutputs tick(int n = 1) {
    HardwareOutputs out;
    for (int i = 0; i < n; ++i) out = fw.step(in, kDt);
    return out;
  }
};
}  // namespace

TEST(Firmware, NothingStreamedOrDrivenBeforeTheFirstTimesync) {
  Rig rig;
  rig.fw.on_pwm_command(pwm(0.5f, 0.5f));
  const auto out = rig.tick(10);
  EXPECT_FALSE(rig.fw.telemetry().valid);
  EXPECT_EQ(out.duty[0], 0.0f);
  EXPECT_EQ(rig.fw.status().commands_ignored, 1);
  rig.fw.on_timesync(timesync(1'700'000'000'000'000));
  rig.tick();
  EXPECT_TRUE(rig.fw.telemetry().valid);
  // Stamped with host time: the offset maps the boot clock onto the timesync's utime.
  EXPECT_NEAR(static_cast<double>(rig.fw.telemetry().odometry.utime), 1'700'000'000'000'000.0 + kDt * 1e6, 2.0);
}

TEST(Firmware, PwmModeDrivesTheMotorsWithPolarity) {
  CalibrationRecord cal = table2_calibration();
  cal.motor_polarity = {1, -1, 1};
  Firmware fw(FirmwareParams{}, Geometry{}, cal);
  HardwareInputs in;
  fw.on_timesync(timesync(1000));
  fw.on_pwm_command(pwm(0.4f, 0.3f));
  const auto out = fw.step(in, kDt);
  EXPECT_FLOAT_EQ(out.duty[0], 0.4f);
  EXPECT_FLOAT_EQ(out.duty[1], -0.3f);
  EXPECT_FLOAT_EQ(fw.telemetry().motor_pwm.pwm[1], 0.3f);
  EXPECT_EQ(fw.status().mode, DriveMode::kPwm);
}

TEST(Firmware, CommandTimeoutStopsAfterHalfASecond) {
  Rig rig;
  rig.fw.on_timesync(timesync(1000));
  rig.fw.on_pwm_command(pwm(0.4f, 0.4f));
  int ticks_driving = 0;
  for (int i = 0; i < 220; ++i) {
    if (i % 50 == 0) rig.fw.on_timesync(timesync(1000 + i));
    if (rig.tick().duty[0] != 0.0f) ++ticks_driving;
  }
  // 0.5 s at 220 Hz = 110 ticks, then stopped.
  EXPECT_NEAR(ticks_driving, 110, 1);
  EXPECT_EQ(rig.fw.status().command_timeouts, 1);
  EXPECT_EQ(rig.fw.status().mode, DriveMode::kStopped);
}

TEST(Firmware, TimesyncLossStopsAndIgnoresCommandsUntilTheNextOne) {
  Rig rig;
  rig.fw.on_timesync(timesync(1000));
  int i = 0;
  int last_driving = -1;
  for (; i < 330; ++i) {  // 1.5 s, commands every tick, no further timesync
    rig.fw.on_pwm_command(pwm(0.4f, 0.4f));
    if (rig.tick().duty[0] != 0.0f) last_driving = i;
  }
  EXPECT_NEAR(last_driving, 219, 1);  // stopped right after 1 s
  EXPECT_TRUE(rig.fw.status().timesync_lost);
  EXPECT_GT(rig.fw.status().commands_ignored, 100);
  EXPECT_EQ(rig.fw.status().timesync_losses, 1);
  EXPECT_TRUE(rig.fw.telemetry().valid);  // still streaming
  rig.fw.on_timesync(timesync(5000));
  rig.fw.on_pwm_command(pwm(0.4f, 0.4f));
  EXPECT_FLOAT_EQ(rig.tick().duty[0], 0.4f);
}

TEST(Firmware, InvalidCalibrationNeverDrivesAndSaysWhy) {
  CalibrationRecord cal = table2_calibration();
  cal.itrcpt_neg[0] = 0.1f;
  Firmware fw(FirmwareParams{}, Geometry{}, cal);
  EXPECT_FALSE(fw.status().calibration_ok);
  EXPECT_STREQ(fw.status().calibration_error, "itrcpt_neg[0] = 0.1: must be <= 0");
  HardwareInputs in;
  fw.on_timesync(timesync(1000));
  fw.on_pwm_command(pwm(0.5f, 0.5f));
  EXPECT_EQ(fw.step(in, kDt).duty[0], 0.0f);
  fw.on_body_velocity_command(twist(0.2f, 0.0f));
  for (int i = 0; i < 10; ++i) EXPECT_EQ(fw.step(in, kDt).duty[1], 0.0f);
}

TEST(Firmware, EncodersOdometryAndResets) {
  Rig rig;
  rig.fw.on_timesync(timesync(1000));
  rig.tick();
  // Drive "forward" one wheel revolution: left +3744, right -3744 (mirror-mounted).
  for (int i = 1; i <= 100; ++i) {
    rig.in.encoder_counts[0] = 3744 * i / 100;
    rig.in.encoder_counts[1] = -3744 * i / 100;
    rig.tick();
  }
  const auto& t = rig.fw.telemetry();
  EXPECT_EQ(t.encoders.ticks[0], 3744);
  EXPECT_EQ(t.encoders.ticks[1], -3744);
  EXPECT_NEAR(t.odometry.x, 2.0 * M_PI * 0.04185, 1e-4);
  EXPECT_NEAR(t.odometry.theta, 0.0, 1e-6);
  EXPECT_EQ(t.encoders.delta_time, 4545);
  msgs::mbot_encoders_t reset{};
  reset.ticks[0] = 10;
  rig.fw.on_encoders_reset(reset);
  msgs::pose2D_t pose{};
  pose.x = 1.0f;
  pose.theta = 0.5f;
  rig.fw.on_odometry_reset(pose);
  rig.tick();
  EXPECT_EQ(rig.fw.telemetry().encoders.ticks[0], 10);
  EXPECT_EQ(rig.fw.telemetry().encoders.ticks[1], 0);
  EXPECT_FLOAT_EQ(rig.fw.telemetry().odometry.x, 1.0f);
  EXPECT_FLOAT_EQ(rig.fw.telemetry().odometry.theta, 0.5f);
}

TEST(Firmware, EncoderPolarityFlipsCounts) {
  CalibrationRecord cal = table2_calibration();
  cal.encoder_polarity = {-1, 1, 1};
  Firmware fw(FirmwareParams{}, Geometry{}, cal);
  HardwareInputs in;
  fw.on_timesync(timesync(1));
  fw.step(in, kDt);
  in.encoder_counts[0] = 100;
  fw.step(in, kDt);
  EXPECT_EQ(fw.telemetry().encoders.ticks[0], -100);
  EXPECT_EQ(fw.telemetry().encoders.delta_ticks[0], -100);
}

TEST(Firmware, BadCommandValuesAreSanitised) {
  Rig rig;
  rig.fw.on_timesync(timesync(1));
  rig.fw.on_pwm_command(pwm(std::nanf(""), 7.0f));
  const auto out = rig.tick();
  EXPECT_EQ(out.duty[0], 0.0f);
  EXPECT_EQ(out.duty[1], 1.0f);
  rig.fw.on_body_velocity_command(twist(std::nanf(""), INFINITY));
  for (int i = 0; i < 5; ++i) {
    const auto o = rig.tick();
    EXPECT_TRUE(std::isfinite(o.duty[0]));
  }
}
