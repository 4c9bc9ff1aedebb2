#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "logtools/odometry_drift.hpp"

namespace botlab::logtools {
namespace {

std::vector<Pose2D> straight_line(int steps, double step) {
  std::vector<Pose2D> p;
  for (int i = 0; i <= steps; ++i) p.push_back({1.0 + i * step * std::cos(0.3), 2.0 + i * step * std::sin(0.3), 0.3});
  return p;
}

TEST(OdometryDrift, NoNoiseReproducesThePoses) {
  DriftModel m{0.0, 0.0, 0.0, 0.0, 3};
  std::vector<Pose2D> p = straight_line(50, 0.1);
  p[10].theta = 1.0;  // a turn on the way
  const auto o = drift_odometry(p, m);
  ASSERT_EQ(o.size(), p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(o[i].x, p[i].x, 1e-9);
    EXPECT_NEAR(o[i].y, p[i].y, 1e-9);
    EXPECT_NEAR(angle_diff(o[i].theta, p[i].theta), 0.0, 1e-9);
  }
}

TEST(OdometryDrift, BiasesScaleTheDistanceAndTurnPerMetre) {
  DriftModel m{0.0, 0.02, 0.0, 0.25 * std::numbers::pi / 180.0, 1};
  const auto p = straight_line(100, 0.1);  // 10 m
  const auto o = drift_odometry(p, m);
  EXPECT_NEAR(angle_diff(o.back().theta, p.back().theta), 2.5 * std::numbers::pi / 180.0, 1e-9);
  double length = 0.0;
  for (size_t i = 1; i < o.size(); ++i) length += std::hypot(o[i].x - o[i - 1].x, o[i].y - o[i - 1].y);
  EXPECT_NEAR(length, 10.2, 1e-9);
}

TEST(OdometryDrift, DeterministicPerSeed) {
  const auto p = straight_line(100, 0.2);
  DriftModel a, b;
  a.seed = b.seed = 4;
  DriftModel c;
  c.seed = 5;
  const auto oa = drift_odometry(p, a), ob = drift_odometry(p, b), oc = drift_odometry(p, c);
  EXPECT_EQ(oa.back().x, ob.back().x);
  EXPECT_NE(oa.back().x, oc.back().x);
  // 20 m with 2.5 deg/m random and 0.25 deg/m bias: the odometry ends far from the truth.
  EXPECT_GT(std::hypot(oa.back().x - p.back().x, oa.back().y - p.back().y), 0.3);
  EXPECT_TRUE(drift_odometry({}, a).empty());
}

}  // namespace
}  // namespace botlab::logtools
