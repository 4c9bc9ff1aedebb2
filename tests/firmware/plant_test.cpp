#include <gtest/gtest.h>

#include <cmath>

#include "firmware/plant/plant.hpp"

using namespace botlab::plant;

namespace {
void run(Plant& p, double seconds, double dt = 1.0 / 220.0) {
  const int n = static_cast<int>(std::round(seconds / dt));
  for (int i = 0; i < n; ++i) p.advance(dt);
}
}  // namespace

TEST(Plant, SteadyStateFollowsTheTable2Model) {
  PlantParams params;
  Plant p(params, 1);
  p.set_duty({0.5f, 0.5f, 0.0f});
  run(p, 1.0);
  EXPECT_NEAR(p.state().wheel_speed[0], (0.5 - 0.065) / 0.071, 1e-3);
  EXPECT_NEAR(p.state().wheel_speed[1], (0.5 - 0.071) / 0.065, 1e-3);
  p.set_duty({-0.5f, -0.5f, 0.0f});
  run(p, 1.0);
  EXPECT_NEAR(p.state().wheel_speed[0], (-0.5 + 0.070) / 0.066, 1e-3);
  EXPECT_NEAR(p.state().wheel_speed[1], (-0.5 + 0.070) / 0.067, 1e-3);
}

TEST(Plant, FirstOrderResponse) {
  PlantParams params;
  Plant p(params, 1);
  p.set_duty({0.5f, 0.0f, 0.0f});
  run(p, params.motor_time_constant, 0.0001);
  const double target = (0.5 - 0.065) / 0.071;
  EXPECT_NEAR(p.state().wheel_speed[0], target * (1.0 - std::exp(-1.0)), 0.02 * target);
}

TEST(Plant, StaticFrictionHoldsBelowTheIntercept) {
  Plant p(PlantParams{}, 1);
  p.set_duty({0.06f, -0.065f, 0.0f});
  run(p, 1.0);
  EXPECT_EQ(p.state().wheel_speed[0], 0.0);
  EXPECT_EQ(p.state().wheel_speed[1], 0.0);
  EXPECT_EQ(p.hardware_inputs().encoder_counts[0], 0);
  // Duty removed from a spinning wheel: it stops and stays stopped.
  p.set_duty({0.8f, 0.8f, 0.0f});
  run(p, 0.5);
  p.set_duty({0.0f, 0.0f, 0.0f});
  run(p, 0.3);
  EXPECT_EQ(p.state().wheel_speed[0], 0.0);
  EXPECT_EQ(p.state().wheel_speed[1], 0.0);
}

TEST(Plant, MirrorMountedEncodersAndForwardMotion) {
  Plant p(PlantParams{}, 1);
  // Left motor positive, right motor negative = both wheels forward.
  p.set_duty({0.4f, -0.4f, 0.0f});
  run(p, 2.0);
  const auto in = p.hardware_inputs();
  EXPECT_GT(in.encoder_counts[0], 0);
  EXPECT_LT(in.encoder_counts[1], 0);
  EXPECT_GT(p.state().pose.x, 0.1);
  // Encoder quantisation: 3744 counts per wheel revolution.
  EXPECT_EQ(in.encoder_counts[0],
            static_cast<int64_t>(std::floor(p.state().wheel_angle[0] * 3744.0 / (2.0 * M_PI))));
}

TEST(Plant, EncoderWiringFlipsTheCountSign) {
  PlantParams params;
  params.left_encoder_wiring = -1;
  params.right_motor_wiring = -1;
  Plant p(params, 1);
  p.set_duty({0.4f, 0.4f, 0.0f});
  run(p, 0.5);
  EXPECT_LT(p.hardware_inputs().encoder_counts[0], 0);
  EXPECT_LT(p.state().wheel_speed[1], 0.0);  // swapped motor leads
}

TEST(Plant, ImuAt200HzWithBiasAndNoise) {
  PlantParams params;
  params.gyro_bias_walk = 0.0;
  Plant p(params, 7);
  uint32_t seq0 = p.hardware_inputs().imu.sequence;
  run(p, 1.0, 0.001);
  EXPECT_NEAR(static_cast<double>(p.hardware_inputs().imu.sequence - seq0), 200.0, 1.0);
  // Still robot: gyro z averages to the bias.
  double sum = 0.0;
  int n = 0;
  uint32_t last = 0;
  for (int i = 0; i < 4000; ++i) {
    p.advance(0.001);
    const auto imu = p.hardware_inputs().imu;
    if (imu.sequence != last) sum += imu.gyro[2], ++n, last = imu.sequence;
  }
  EXPECT_NEAR(sum / n, params.gyro_bias_initial, 4.0 * params.gyro_noise_std / std::sqrt(n));
  EXPECT_NEAR(p.hardware_inputs().imu.accel[2], 9.81, 0.5);
}

TEST(Plant, SameSeedSameRunDifferentSeedDifferentNoise) {
  auto trace = [](uint64_t seed) {
    Plant p(PlantParams{}, seed);
    p.set_duty({0.5f, -0.3f, 0.0f});
    double acc = 0.0;
    for (int i = 0; i < 500; ++i) {
      p.advance(1.0 / 220.0);
      acc += p.hardware_inputs().imu.gyro[2] + p.state().pose.x;
    }
    return acc;
  };
  EXPECT_EQ(trace(3), trace(3));
  EXPECT_NE(trace(3), trace(4));
}

TEST(Plant, SlipGrowsWithWheelAccelerationAndGroundTruthLagsTheEncoders) {
  PlantParams params;
  params.slip_per_wheel_accel = 0.01;
  Plant slippy(params, 1);
  params.slip_per_wheel_accel = 0.0;
  Plant grippy(params, 1);
  for (Plant* p : {&slippy, &grippy}) {
    p->set_duty({0.9f, -0.9f, 0.0f});
    run(*p, 0.5);
  }
  // Same wheel motion, less ground covered with slip.
  EXPECT_NEAR(slippy.state().wheel_angle[0], grippy.state().wheel_angle[0], 1e-9);
  EXPECT_LT(slippy.state().pose.x, grippy.state().pose.x - 0.005);
  // Steady state: no acceleration, no slip.
  EXPECT_NEAR(slippy.state().slip[0], 0.0, 1e-6);
}

TEST(Plant, GroundTruthArcIsExact) {
  PlantParams params;
  params.slip_per_wheel_accel = 0.0;
  Plant p(params, 1);
  p.set_duty({0.0f, -0.5f, 0.0f});  // right wheel forward only: pivot about the left wheel
  run(p, 3.0);
  // The robot centre stays on a circle of radius b/2 around the left wheel at (0, b/2).
  const double b = params.track_width;
  const auto& pose = p.state().pose;
  EXPECT_NEAR(std::hypot(pose.x, pose.y - b / 2), b / 2, 1e-9);
  EXPECT_GT(pose.theta, 0.5);
}

TEST(Plant, BadInputIsIgnored) {
  Plant p(PlantParams{}, 1);
  p.set_duty({std::nanf(""), 5.0f, 0.0f});
  p.advance(std::nan(""));
  p.advance(-1.0);
  p.advance(0.1);
  EXPECT_EQ(p.state().wheel_speed[0], 0.0);
  EXPECT_GT(p.state().wheel_speed[1], 0.0);
}
