#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/pose2d.hpp"

using namespace botlab;
constexpr double kPi = std::numbers::pi;

TEST(Angle, WrapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(2 * kPi + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(-2 * kPi - 0.1), -0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(1000.0), std::remainder(1000.0, 2 * kPi), 1e-9);
  EXPECT_TRUE(std::isnan(wrap_angle(std::nan(""))));
}

TEST(Angle, DifferenceTakesTheShortWay) {
  EXPECT_NEAR(angle_diff(kPi - 0.1, -kPi + 0.1), -0.2, 1e-12);
  EXPECT_NEAR(angle_diff(-kPi + 0.1, kPi - 0.1), 0.2, 1e-12);
  EXPECT_NEAR(angle_diff(0.3, 0.1), 0.2, 1e-12);
}

TEST(Pose, ComposeMovesInTheFirstPosesFrame) {
  const Pose2D a{1.0, 2.0, kPi / 2};
  const Pose2D b{1.0, 0.0, kPi / 2};
  const Pose2D c = compose(a, b);
  EXPECT_NEAR(c.x, 1.0, 1e-12);
  EXPECT_NEAR(c.y, 3.0, 1e-12);
  EXPECT_NEAR(c.theta, kPi, 1e-12);
}

TEST(Pose, InverseUndoesCompose) {
  const Pose2D p{0.3, -1.2, 2.5};
  const Pose2D id = compose(p, inverse(p));
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.theta, 0.0, 1e-12);
  const Pose2D id2 = compose(inverse(p), p);
  EXPECT_NEAR(id2.x, 0.0, 1e-12);
  EXPECT_NEAR(id2.y, 0.0, 1e-12);
}

TEST(Pose, RelativeIsInverseCompose) {
  const Pose2D from{1.0, 1.0, kPi / 4};
  const Pose2D to{2.0, 2.0, kPi / 2};
  const Pose2D r = relative(from, to);
  EXPECT_NEAR(r.x, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(r.y, 0.0, 1e-12);
  EXPECT_NEAR(r.theta, kPi / 4, 1e-12);
  const Pose2D back = compose(from, r);
  EXPECT_NEAR(back.x, to.x, 1e-12);
  EXPECT_NEAR(back.y, to.y, 1e-12);
  EXPECT_NEAR(distance(from, to), std::sqrt(2.0), 1e-12);
}

TEST(Pose, InterpolatesPositionLinearlyAndHeadingAcrossTheWrap) {
  const StampedPose a{1000, {0.0, 0.0, kPi - 0.1}};
  const StampedPose b{2000, {1.0, -2.0, -kPi + 0.1}};
  const Pose2D mid = interpolate(a, b, 1500);
  EXPECT_NEAR(mid.x, 0.5, 1e-12);
  EXPECT_NEAR(mid.y, -1.0, 1e-12);
  EXPECT_NEAR(std::abs(mid.theta), kPi, 1e-12);  // through pi, not through 0
  const Pose2D quarter = interpolate(a, b, 1250);
  EXPECT_NEAR(quarter.theta, kPi - 0.05, 1e-12);
  const Pose2D at_end = interpolate(a, b, 2000);
  EXPECT_NEAR(at_end.x, 1.0, 1e-12);
  const Pose2D same = interpolate(a, StampedPose{1000, {5, 5, 0}}, 1000);
  EXPECT_DOUBLE_EQ(same.x, 5.0);
}
