#include <gtest/gtest.h>

#include <cmath>

#include "common/channels.hpp"
#include "common/conversions.hpp"
#include "motion/motion_node.hpp"
#include "motion/paths.hpp"

using namespace botlab;
using namespace botlab::motion;

TEST(MotionNode, SilentBeforeTimesyncThenAcknowledges) {
  MotionNode node;
  const auto path = to_path_message(square_path({0, 0, 0}, 1.0, 1), 1234);
  EXPECT_FALSE(node.tick(10).has_value());
  EXPECT_FALSE(node.on_path(path, 20).has_value()) << "no acknowledgement before the first timesync";
  node.on_timesync(mbot_lcm_msgs::timestamp_t{}, 30);
  const auto ack = node.on_path(path, 40);  // sent again: acknowledged, not restarted
  ASSERT_TRUE(ack.has_value());
  EXPECT_EQ(ack->creation_time, 1234);
  EXPECT_EQ(ack->channel, channels::kControllerPath);
  EXPECT_EQ(node.paths_accepted(), 1);
  node.on_odometry(to_lcm(Pose2D{0, 0, 0}, 50), 50);
  const auto cmd = node.tick(60);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_GT(cmd->vx, 0.0f);
  EXPECT_EQ(cmd->utime, 60);
}

TEST(MotionNode, EmptyPathStops) {
  MotionNode node;
  node.on_timesync({}, 0);
  node.on_odometry(to_lcm(Pose2D{0, 0, 0}, 1), 1);
  ASSERT_TRUE(node.on_path(to_path_message(square_path({0, 0, 0}, 1.0, 1), 5), 2));
  EXPECT_GT(node.tick(3)->vx, 0.0f);
  ASSERT_TRUE(node.on_path(to_path_message({}, 6), 4));
  const auto cmd = node.tick(5);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_EQ(cmd->vx, 0.0f);
  EXPECT_EQ(cmd->wz, 0.0f);
}

TEST(MotionNode, PrefersFreshSlamPoseElseOdometry) {
  MotionNode node;
  node.on_timesync({}, 0);
  ASSERT_TRUE(node.on_path(to_path_message(waypoint_path({0, 0, 0}, {{2, 0}}), 7), 0));
  // Odometry says heading along the path; SLAM says facing the other way.
  node.on_odometry(to_lcm(Pose2D{0, 0, 0}, 0), 0);
  node.on_slam_pose(to_lcm(Pose2D{0, 0, 3.0}, 0), 1000);
  EXPECT_TRUE(node.using_slam(2000));
  EXPECT_EQ(node.tick(2000)->vx, 0.0f) << "SLAM pose faces away: turn in place";
  EXPECT_FALSE(node.using_slam(1000 + 600000));
  EXPECT_GT(node.tick(1000 + 600000)->vx, 0.0f) << "stale SLAM pose: odometry is used";
}

TEST(MotionNode, SlamPoseIsBroughtUpToDateWithOdometry) {
  MotionNode node;
  node.on_timesync({}, 0);
  // Odometry drives +x at 0.5 m/s from (0, 0) in its own frame; SLAM (another frame: rotated by
  // 90 degrees, offset) stamped at t = 0.1 s is received at t = 0.2 s.
  for (int64_t t = 0; t <= 200000; t += 5000) node.on_odometry(to_lcm(Pose2D{0.5 * t * 1e-6, 0, 0}, t), t);
  node.on_slam_pose(to_lcm(Pose2D{1.0, 2.0, M_PI / 2}, 100000), 200000);
  const auto p = node.current_pose(200000);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 1.0, 1e-6);   // 5 cm further along the SLAM heading (+y)
  EXPECT_NEAR(p->y, 2.05, 1e-6);
  EXPECT_NEAR(p->theta, M_PI / 2, 1e-6);
  // A SLAM stamp the odometry does not cover: the SLAM pose as it is.
  node.on_slam_pose(to_lcm(Pose2D{1.0, 2.0, 0.0}, 900000), 200000);
  EXPECT_NEAR(node.current_pose(200000)->x, 1.0, 1e-9);
  // Non-finite odometry is ignored.
  mbot_lcm_msgs::pose2D_t bad = to_lcm(Pose2D{0, 0, 0}, 210000);
  bad.x = NAN;
  node.on_odometry(bad, 210000);
  EXPECT_TRUE(std::isfinite(node.current_pose(700000)->x));
}

TEST(MotionNode, MalformedPathsAreRefusedAndCounted) {
  MotionNode node;
  node.on_timesync({}, 0);
  auto path = to_path_message(waypoint_path({0, 0, 0}, {{1, 0}}), 9);
  path.path[1].x = NAN;
  EXPECT_FALSE(node.on_path(path, 1).has_value());
  auto wrong = to_path_message(waypoint_path({0, 0, 0}, {{1, 0}}), 10);
  wrong.path_length = 5;
  EXPECT_FALSE(node.on_path(wrong, 1).has_value());
  EXPECT_EQ(node.rejected_paths(), 2);
  EXPECT_FALSE(node.controller().has_path());
}
