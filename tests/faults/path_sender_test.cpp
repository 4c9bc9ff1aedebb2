// drive_square / drive_maze (PathSender): the path is re-sent until acknowledged, the program
// waits until the robot has driven it, and a controller restart (MBOT_VEL_CMD silent, then back)
// makes it send what remains of the path again, with a new stamp, until acknowledged.
#include <gtest/gtest.h>

#include "motion/path_sender.hpp"
#include "motion/paths.hpp"

using namespace botlab;
using namespace botlab::motion;

namespace {
constexpr int64_t kMs = 1000;
}

TEST(PathSender, ResendsUntilAcknowledgedThenWaitsForTheDrive) {
  PathSender s(square_path({0, 0, 0}, 1.0, 1));
  ASSERT_EQ(s.path().size(), 5u);
  s.on_pose({0, 0, 0});
  auto m = s.tick(0, 1000);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->utime, 1000);
  EXPECT_FALSE(s.tick(500 * kMs, 2000).has_value());  // not yet a second later
  const auto again = s.tick(1000 * kMs, 3000);
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->utime, 1000);  // the same path: a live controller does not restart it
  s.on_ack(1000);
  EXPECT_TRUE(s.acknowledged());
  EXPECT_FALSE(s.tick(5000 * kMs, 4000).has_value());
  EXPECT_FALSE(s.done()) << "acknowledged is not driven";
  // The robot drives the square: corners within the visit radius, the end within tolerance.
  for (const Pose2D& p : {Pose2D{0.9, 0.1, 0}, Pose2D{1.1, 0.9, 0}, Pose2D{0.2, 1.0, 0}, Pose2D{0.0, 0.5, 0}}) {
    s.on_pose(p);
    EXPECT_FALSE(s.done());
  }
  s.on_pose({0.02, 0.03, 0});
  EXPECT_TRUE(s.done());
}

TEST(PathSender, WaypointsCountOnlyInOrder) {
  PathSender s(square_path({0, 0, 0}, 1.0, 1));
  s.on_pose({0, 0, 0});
  s.on_pose({0, 1, 0});  // the third corner first: not yet
  EXPECT_EQ(s.progress(), 1u);
  s.on_pose({1, 0, 0});
  EXPECT_EQ(s.progress(), 2u);
}

TEST(PathSender, AControllerRestartGetsTheRemainingPath) {
  PathSender s(square_path({0, 0, 0}, 1.0, 1));
  s.on_pose({0, 0, 0});
  ASSERT_TRUE(s.tick(0, 1000).has_value());
  s.on_ack(1000);
  for (int64_t t = 0; t <= 2000; t += 40) {
    s.on_command(t * kMs);
    EXPECT_FALSE(s.tick(t * kMs, 1000 + t).has_value());
  }
  s.on_pose({1.0, 0.05, 0});  // past the first corner
  // The controller dies: no commands for more than a second. Nothing to send to nobody.
  EXPECT_FALSE(s.tick(3200 * kMs, 5000).has_value());
  EXPECT_EQ(s.controller_restarts(), 0);
  // A new controller: it publishes (zero) commands, without our path.
  s.on_command(4000 * kMs);
  EXPECT_EQ(s.controller_restarts(), 1);
  const auto rest = s.tick(4000 * kMs, 9000);
  ASSERT_TRUE(rest.has_value());
  EXPECT_EQ(rest->utime, 9000);
  EXPECT_FALSE(s.acknowledged());
  ASSERT_EQ(rest->path_length, 4);  // the robot's pose + the 3 waypoints still ahead
  EXPECT_FLOAT_EQ(rest->path[0].x, 1.0f);
  EXPECT_FLOAT_EQ(rest->path[1].x, 1.0f);
  EXPECT_FLOAT_EQ(rest->path[1].y, 1.0f);
  // Re-sent until the new controller acknowledges it.
  s.on_command(5000 * kMs);
  const auto again = s.tick(5000 * kMs, 10000);
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->utime, 9000);
  s.on_ack(9000);
  EXPECT_FALSE(s.tick(6000 * kMs, 11000).has_value());
}
