// The report's odometry test (§III.A.2, Table III) on the plant with wheel slip and gyro bias:
// drive 1 m straight, then turn 360 degrees in place; heading error with encoders only vs with
// gyrodometry. Both estimators see the same sensor data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "firmware/control/firmware.hpp"
#include "firmware/plant/plant.hpp"

using namespace botlab::firmware;
using namespace botlab::plant;

namespace {
struct Outcome {
  double x_err_enc, x_err_gyro, heading_err_enc, heading_err_gyro, heading_err_pure_gyro;
};

Outcome run(uint64_t seed, double threshold) {
  PlantParams pp;
  pp.slip_per_wheel_accel = 0.006;  // a slippery floor
  pp.max_slip = 0.6;
  // gyro: the plant's defaults (0.002 rad/s initial bias, 0.0005 rad/s/sqrt(s) walk, 0.003 rad/s noise)
  Plant plant(pp, seed);
  FirmwareParams gyro_params, enc_params;
  gyro_params.odometry.use_gyrodometry = true;
  gyro_params.odometry.gyrodometry_threshold = threshold;
  enc_params.odometry.use_gyrodometry = false;
  Firmware driver(gyro_params, Geometry{}, table2_calibration());    // drives, gyrodometry
  Firmware observer(enc_params, Geometry{}, table2_calibration());   // same data, encoders only
  mbot_lcm_msgs::timestamp_t ts{};
  const double dt = 1.0 / 220.0;
  int tick = 0;
  auto drive = [&](float vx, float wz, double seconds) {
    const int n = static_cast<int>(std::round(seconds / dt));
    for (int i = 0; i < n; ++i, ++tick) {
      if (tick % 110 == 0) driver.on_timesync(ts), observer.on_timesync(ts);
      if (tick % 11 == 0) {
        mbot_lcm_msgs::twist2D_t cmd{};
        cmd.vx = vx;
        cmd.wz = wz;
        driver.on_body_velocity_command(cmd);
      }
      plant.advance(dt);
      const HardwareInputs in = plant.hardware_inputs();
      plant.set_duty(driver.step(in, dt).duty);
      observer.step(in, dt);
    }
  };
  Outcome o{};
  // 1 m straight (the report pushed the robot; here it drives itself), then rest.
  drive(0.25f, 0.0f, 4.0);
  drive(0.0f, 0.0f, 1.0);
  o.x_err_enc = observer.odometry_pose().x - plant.state().pose.x;
  o.x_err_gyro = driver.odometry_pose().x - plant.state().pose.x;
  // 360 degrees in place at 2 rad/s, then rest.
  drive(0.0f, 2.0f, M_PI);
  drive(0.0f, 0.0f, 1.0);
  const double truth = plant.state().pose.theta;
  o.heading_err_enc = std::remainder(observer.odometry_pose().theta - truth, 2 * M_PI);
  o.heading_err_gyro = std::remainder(driver.odometry_pose().theta - truth, 2 * M_PI);
  o.heading_err_pure_gyro = std::remainder(driver.telemetry().imu.angles_rpy[2] - truth, 2 * M_PI);
  std::printf("[ figures ] threshold %g, seed %llu: turned %.3f rad (true); heading error encoders only %+.4f rad, gyrodometry %+.4f rad "
              "(gyro alone %+.4f rad); x error after 1 m: encoders %+.4f m, gyrodometry %+.4f m\n",
              threshold, static_cast<unsigned long long>(seed), truth, o.heading_err_enc, o.heading_err_gyro,
              o.heading_err_pure_gyro, o.x_err_enc, o.x_err_gyro);
  return o;
}
}  // namespace

TEST(OdometryOnPlant, GyrodometryRemovesTheSlipHeadingError) {
  const double default_threshold = FirmwareParams{}.odometry.gyrodometry_threshold;
  double mean_gyro[2] = {0.0, 0.0};
  double enc = 0.0;
  const int kRuns = 5;
  const double thresholds[2] = {default_threshold, 0.0001};
  for (int t = 0; t < 2; ++t) {
    enc = 0.0;
    for (uint64_t seed = 1; seed <= kRuns; ++seed) {
      const Outcome o = run(seed, thresholds[t]);
      enc += std::abs(o.heading_err_enc);
      mean_gyro[t] += std::abs(o.heading_err_gyro);
    }
    enc /= kRuns;
    mean_gyro[t] /= kRuns;
    std::printf("[ figures ] mean |heading error| over %d runs: encoders only %.4f rad, gyrodometry (threshold %g rad/tick) "
                "%.4f rad (report Table III: 0.8 -> 0.02 rad)\n",
                kRuns, enc, thresholds[t], mean_gyro[t]);
  }
  EXPECT_GT(enc, 0.05);                // slip makes encoder-only heading wrong
  EXPECT_LT(mean_gyro[0], 0.05);       // the gyro fixes it, bias and all
  EXPECT_LT(mean_gyro[0], enc / 3.0);
  EXPECT_LT(mean_gyro[1], mean_gyro[0]);  // a tighter threshold trusts the gyro more while turning
}
