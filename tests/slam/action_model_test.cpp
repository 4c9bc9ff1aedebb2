#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "slam/action_model.hpp"

namespace botlab::slam {
namespace {

TEST(ActionModel, DecomposesForwardMotion) {
  const MotionDelta d = decompose_motion({0, 0, 0}, {1.0, 1.0, M_PI / 2});
  EXPECT_NEAR(d.rot1, M_PI / 4, 1e-12);
  EXPECT_NEAR(d.trans, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(d.rot2, M_PI / 4, 1e-12);
  const Pose2D back = apply_motion({0, 0, 0}, d);
  EXPECT_NEAR(back.x, 1.0, 1e-12);
  EXPECT_NEAR(back.y, 1.0, 1e-12);
  EXPECT_NEAR(back.theta, M_PI / 2, 1e-12);
}

TEST(ActionModel, BackwardsDrivingIsSmallRotations) {
  const MotionDelta d = decompose_motion({0, 0, 0.1}, {-0.1 * std::cos(0.1), -0.1 * std::sin(0.1), 0.1});
  EXPECT_NEAR(d.rot1, 0.0, 1e-9);
  EXPECT_NEAR(d.rot2, 0.0, 1e-9);
  EXPECT_NEAR(d.trans, -0.1, 1e-12);
  const Pose2D p = apply_motion({0, 0, 0.1}, d);
  EXPECT_NEAR(p.x, -0.1 * std::cos(0.1), 1e-12);
}

TEST(ActionModel, AngleWrapGivesSmallRotation) {
  const MotionDelta d = decompose_motion({0, 0, 3.1}, {0, 0, -3.1});
  EXPECT_NEAR(d.rot1 + d.rot2, 2 * M_PI - 6.2, 1e-12);
}

TEST(ActionModel, ThresholdsAndNoiseProportionalToMotion) {
  ActionModelParams p;
  p.min_sigma_trans = 0.0;  // the pure report model (eqs. 27-29)
  p.min_sigma_rot = 0.0;
  ActionModel model(p);
  EXPECT_FALSE(model.update_odometry({0, 0, 0}));  // initialises
  EXPECT_FALSE(model.update_odometry({0.005, 0, 0.005}));
  EXPECT_TRUE(model.update_odometry({0.2, 0, 0}));
  EXPECT_NEAR(model.sigma_trans(), 0.005 * 0.2, 1e-12);
  EXPECT_NEAR(model.sigma_rot1(), 0.0, 1e-12);
  EXPECT_TRUE(model.update_odometry({0.2, 0, 0.5}));  // pure rotation
  EXPECT_NEAR(model.sigma_rot2(), 0.02 * 0.5, 1e-12);
  EXPECT_FALSE(model.update_odometry({NAN, 0, 0}));
  p.min_sigma_trans = 0.004;
  p.min_sigma_rot = 0.003;
  ActionModel floored(p);
  floored.update_odometry({0, 0, 0});
  EXPECT_TRUE(floored.update_odometry({0.2, 0, 0}));
  EXPECT_NEAR(floored.sigma_trans(), 0.004, 1e-12);
  EXPECT_NEAR(floored.sigma_rot1(), 0.003, 1e-12);
}

TEST(ActionModel, SamplesHaveTheModelledSpread) {
  ActionModelParams p;
  ActionModel model(p);
  model.update_odometry({0, 0, 0});
  model.update_odometry({1.0, 0, 0.0});
  Rng rng(3);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Pose2D s = model.sample({0, 0, 0}, rng);
    sum += s.x;
    sum2 += s.x * s.x;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.0, 1e-3);
  EXPECT_NEAR(sd, 0.005, 5e-4);
}

}  // namespace
}  // namespace botlab::slam
