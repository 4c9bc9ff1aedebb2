#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "motion/carrot_controller.hpp"
#include "motion/paths.hpp"

using namespace botlab;
using namespace botlab::motion;

namespace {

// Ideal unicycle integration of a command for dt seconds.
Pose2D integrate(const Pose2D& p, const VelocityCommand& c, double dt) {
  Pose2D out = p;
  const int n = 10;
  for (int i = 0; i < n; ++i) {
    out.x += c.v * std::cos(out.theta) * dt / n;
    out.y += c.v * std::sin(out.theta) * dt / n;
    out.theta = wrap_angle(out.theta + c.omega * dt / n);
  }
  return out;
}

}  // namespace

TEST(Carrot, EquationsOnAStraightPath) {
  CarrotParams p;
  CarrotController c(p);
  c.set_path({{0, 0, 0}, {2, 0, 0}});
  // On the path, heading along it: full speed, no turn.
  VelocityCommand cmd = c.update({0, 0, 0});
  EXPECT_DOUBLE_EQ(cmd.v, p.max_speed);
  EXPECT_NEAR(cmd.omega, 0.0, 1e-12);
  // Offset to the right by 0.1 m: carrot at lookahead along the path, alpha = atan2(0.1, ~lookahead).
  c.set_path({{0, 0, 0}, {2, 0, 0}});
  cmd = c.update({0.5, -0.1, 0.0});  // starts behind the robot: progress catches up at once
  const Pose2D carrot = c.carrot();
  EXPECT_NEAR(carrot.x, 0.5 + p.lookahead, 1e-9);
  EXPECT_NEAR(carrot.y, 0.0, 1e-12);
  const double alpha = std::atan2(0.1, p.lookahead);
  EXPECT_NEAR(cmd.omega, p.k_alpha * alpha, 1e-9);  // eq. 20 with k_beta = 0
  EXPECT_DOUBLE_EQ(cmd.v, std::min(p.max_speed, p.kp * std::hypot(p.lookahead, 0.1)));  // eq. 19
}

TEST(Carrot, NearTheTargetSpeedFollowsDistance) {
  CarrotParams p;
  CarrotController c(p);
  c.set_path({{0, 0, 0}, {1, 0, 0}});
  c.update({0.5, 0, 0});
  const VelocityCommand cmd = c.update({0.95, 0, 0});
  EXPECT_NEAR(cmd.v, p.kp * 0.05, 1e-9);
}

TEST(Carrot, TurnsInPlaceWhenAlphaExceeds60Degrees) {
  CarrotParams p;
  CarrotController c(p);
  c.set_path({{0, 0, 0}, {1, 0, 0}});
  VelocityCommand cmd = c.update({0, 0, std::numbers::pi * 0.75});  // facing away: alpha = -135 deg
  EXPECT_EQ(cmd.v, 0.0);
  EXPECT_LT(cmd.omega, 0.0);
  EXPECT_GE(cmd.omega, -p.max_angular_speed);
  cmd = c.update({0, 0, 55.0 * std::numbers::pi / 180.0});  // alpha = -55 deg: drives while turning
  EXPECT_GT(cmd.v, 0.0);
  EXPECT_NEAR(cmd.omega, -std::min(p.max_angular_speed, p.k_alpha * 55.0 * std::numbers::pi / 180.0), 1e-9);
}

TEST(Carrot, EmptyPathAndNonFinitePoseStop) {
  CarrotController c;
  VelocityCommand cmd = c.update({0, 0, 0});
  EXPECT_EQ(cmd.v, 0.0);
  EXPECT_EQ(cmd.omega, 0.0);
  c.set_path({{0, 0, 0}, {1, 0, 0}});
  cmd = c.update({NAN, 0, 0});
  EXPECT_EQ(cmd.v, 0.0);
  c.set_path({});
  EXPECT_FALSE(c.has_path());
}

TEST(Carrot, IdealRobotCompletesFourSquareLoops) {
  CarrotParams p;
  CarrotController c(p);
  const auto path = square_path({0, 0, 0}, 1.0, 4);
  ASSERT_EQ(path.size(), 17u);
  c.set_path(path);
  Pose2D pose{0, 0, 0};
  double max_off = 0.0;
  double t = 0.0;
  const double dt = 0.04;
  for (; t < 120.0 && !c.done(); t += dt) {
    const VelocityCommand cmd = c.update(pose);
    pose = integrate(pose, cmd, dt);
    // Distance to the square's outline.
    const double dx = std::min(std::abs(pose.x), std::abs(pose.x - 1.0));
    const double dy = std::min(std::abs(pose.y), std::abs(pose.y - 1.0));
    const bool inside_x = pose.x > 0 && pose.x < 1, inside_y = pose.y > 0 && pose.y < 1;
    const double off = inside_x && inside_y ? std::min(dx, dy) : (inside_x ? dy : (inside_y ? dx : std::hypot(dx, dy)));
    max_off = std::max(max_off, off);
  }
  EXPECT_TRUE(c.done());
  EXPECT_GT(c.progress(), c.path_length() - p.lookahead);
  EXPECT_NEAR(c.path_length(), 16.0, 1e-9);
  EXPECT_LT(distance(pose, {0, 0, 0}), p.position_tolerance + 1e-9);
  EXPECT_LT(std::abs(angle_diff(pose.theta, 0.0)), p.heading_tolerance_deg * std::numbers::pi / 180.0);
  EXPECT_LT(max_off, 0.15) << "corners are cut by less than the lookahead";
  // 16 m at 0.4 m/s is 40 s, less the cut corners.
  EXPECT_GT(t, 35.0);
  EXPECT_LT(t, 60.0);
}

TEST(Carrot, DeadEndPathTurnsAround) {
  CarrotController c;
  c.set_path(waypoint_path({0, 0, 0}, {{1, 0}, {0, 0}}));
  Pose2D pose{0, 0, 0};
  double max_x = 0.0;
  for (double t = 0; t < 30.0 && !c.done(); t += 0.04) {
    pose = integrate(pose, c.update(pose), 0.04);
    max_x = std::max(max_x, pose.x);
  }
  EXPECT_TRUE(c.done());
  EXPECT_GT(max_x, 0.8);
  EXPECT_LT(max_x, 1.05);
  EXPECT_LT(std::hypot(pose.x, pose.y), 0.05);
}
