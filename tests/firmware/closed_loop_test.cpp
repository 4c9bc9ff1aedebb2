// The firmware driving the plant in-process, the way the simulator embeds it.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/control/firmware.hpp"
#include "firmware/plant/plant.hpp"

using namespace botlab::firmware;
using namespace botlab::plant;

namespace {
constexpr double kDt = 1.0 / 220.0;

struct Robot {
  Plant plant;
  Firmware fw;
  explicit Robot(const PlantParams& pp = {}, const FirmwareParams& fp = {}, uint64_t seed = 1)
      : plant(pp, seed), fw(fp, Geometry{}, table2_calibration()) {}
  void tick() {
    plant.advance(kDt);
    plant.set_duty(fw.step(plant.hardware_inputs(), kDt).duty);
  }
};

mbot_lcm_msgs::twist2D_t twist(float vx, float wz) {
  mbot_lcm_msgs::twist2D_t t{};
  t.vx = vx;
  t.wz = wz;
  return t;
}
}  // namespace

TEST(ClosedLoop, BodyVelocityCommandIsTrackedWithinFivePercent) {
  Robot r;
  mbot_lcm_msgs::timestamp_t ts{};
  r.fw.on_timesync(ts);
  double sum_v = 0.0, sum_w = 0.0, true_v = 0.0, true_w = 0.0;
  int n = 0;
  for (int i = 0; i < 220 * 4; ++i) {
    if (i % 11 == 0) r.fw.on_body_velocity_command(twist(0.25f, 0.5f));
    if (i % 110 == 0) r.fw.on_timesync(ts);
    r.tick();
    if (i >= 220 * 2) {
      sum_v += r.fw.telemetry().vel.vx;
      sum_w += r.fw.telemetry().vel.wz;
      true_v += r.plant.state().vx;
      true_w += r.plant.state().wz;
      ++n;
    }
  }
  EXPECT_NEAR(sum_v / n, 0.25, 0.05 * 0.25);
  EXPECT_NEAR(sum_w / n, 0.5, 0.05 * 0.5);
  EXPECT_NEAR(true_v / n, 0.25, 0.05 * 0.25);
  EXPECT_NEAR(true_w / n, 0.5, 0.05 * 0.5);
}

TEST(ClosedLoop, WheelVelocityModeTracksUnequalWheels) {
  Robot r;
  mbot_lcm_msgs::timestamp_t ts{};
  r.fw.on_timesync(ts);
  mbot_lcm_msgs::mbot_motor_vel_t cmd{};
  cmd.velocity[0] = 6.0f;
  cmd.velocity[1] = -6.0f;
  for (int i = 0; i < 440; ++i) {
    if (i % 11 == 0) r.fw.on_wheel_velocity_command(cmd);
    if (i % 110 == 0) r.fw.on_timesync(ts);
    r.tick();
  }
  EXPECT_NEAR(r.plant.state().wheel_speed[0], 6.0, 0.3);
  EXPECT_NEAR(r.plant.state().wheel_speed[1], -6.0, 0.3);
  EXPECT_GT(r.plant.state().pose.x, 0.3);
  EXPECT_NEAR(r.plant.state().pose.theta, 0.0, 0.05);
}
