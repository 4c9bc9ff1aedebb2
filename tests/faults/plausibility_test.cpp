// Plausibility gates: a pose far outside any room (1e30 m, also 2e4 m), a NaN or Inf field, or a
// speed far beyond the robot's is rejected and counted by the controller, SLAM and the bridge,
// instead of being driven toward, mapped with or forwarded.
#include <gtest/gtest.h>

#include <mbot_lcm_msgs/mbot_imu_t.hpp>
#include <mbot_lcm_msgs/path2D_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/timestamp_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "common/channels.hpp"
#include "common/lcm_bus.hpp"
#include "common/plausibility.hpp"
#include "firmware/host/bridge.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/topics.hpp"
#include "motion/motion_node.hpp"
#include "motion/paths.hpp"
#include "slam/slam_system.hpp"

using namespace botlab;

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

mbot_lcm_msgs::pose2D_t pose(double x, double y, double theta = 0.0, int64_t utime = 1) {
  mbot_lcm_msgs::pose2D_t p{};
  p.utime = utime;
  p.x = static_cast<float>(x);
  p.y = static_cast<float>(y);
  p.theta = static_cast<float>(theta);
  return p;
}
}  // namespace

TEST(Plausibility, Limits) {
  const PlausibleLimits l;
  EXPECT_TRUE(l.pose(9999.0, -9999.0, 100.0));
  EXPECT_FALSE(l.pose(1e30, 0.0, 0.0));
  EXPECT_FALSE(l.pose(0.0, -2e4, 0.0));
  EXPECT_FALSE(l.pose(0.0, 0.0, kNaN));
  EXPECT_FALSE(l.pose(kInf, 0.0, 0.0));
  EXPECT_TRUE(l.velocity(1.0, 0.0, 3.0));
  EXPECT_FALSE(l.velocity(1e6, 0.0, 0.0));
  EXPECT_FALSE(l.velocity(0.0, 0.0, 1e3));
  EXPECT_FALSE(l.velocity(0.0, kNaN, 0.0));
}

TEST(Plausibility, ControllerRefusesAWaypointFarAway) {
  motion::MotionNode node;
  node.on_timesync(mbot_lcm_msgs::timestamp_t{}, 1);
  node.on_odometry(pose(0, 0), 1);
  for (double far : {1e30, 2e4, -1e5}) {
    const auto path = motion::to_path_message({{0.0, 0.0, 0.0}, {far, 0.0, 0.0}}, static_cast<int64_t>(far));
    EXPECT_FALSE(node.on_path(path, 2).has_value());
    EXPECT_FALSE(node.controller().has_path());
    const auto cmd = node.tick(3);
    ASSERT_TRUE(cmd.has_value());
    EXPECT_EQ(cmd->vx, 0.0f) << "drives toward a waypoint " << far << " m away";
  }
  EXPECT_EQ(node.rejected_paths(), 3);
  // A plausible path is still taken.
  EXPECT_TRUE(node.on_path(motion::to_path_message({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}, 77), 4).has_value());
}

TEST(Plausibility, ControllerDropsImplausiblePoses) {
  motion::MotionNode node;
  node.on_timesync(mbot_lcm_msgs::timestamp_t{}, 1);
  node.on_odometry(pose(1.0, 2.0, 0.0, 10), 10);
  node.on_odometry(pose(1e30, 0.0, 0.0, 20), 20);
  node.on_odometry(pose(kNaN, 0.0, 0.0, 30), 30);
  node.on_slam_pose(pose(0.0, kInf, 0.0, 40), 40);
  node.on_slam_pose(pose(-3e4, 0.0, 0.0, 50), 50);
  EXPECT_EQ(node.rejected_poses(), 4);
  const auto p = node.current_pose(60);
  ASSERT_TRUE(p.has_value());
  EXPECT_FLOAT_EQ(static_cast<float>(p->x), 1.0f);
  EXPECT_FALSE(node.using_slam(60));
}

TEST(Plausibility, SlamRejectsOdometryFarAway) {
  slam::SlamParams params;
  params.filter.num_particles = 20;
  slam::SlamSystem slam(params, slam::Mode::kFullSlam);
  EXPECT_TRUE(slam.add_odometry({1000, {0.0, 0.0, 0.0}}));
  EXPECT_FALSE(slam.add_odometry({2000, {1e30, 0.0, 0.0}}));
  EXPECT_FALSE(slam.add_odometry({3000, {0.0, 2e4, 0.0}}));
  EXPECT_FALSE(slam.add_odometry({4000, {0.0, 0.0, std::numeric_limits<double>::infinity()}}));
  EXPECT_TRUE(slam.add_odometry({5000, {0.01, 0.0, 0.0}}));
  EXPECT_EQ(slam.counters().implausible, 3);
  slam::LaserScan scan;
  scan.utime = 5000;
  scan.ranges.assign(30, 1.0f);
  for (int i = 0; i < 30; ++i) scan.thetas.push_back(static_cast<float>(i) * 0.2f);
  ASSERT_TRUE(slam.process_scan(scan));
  EXPECT_LT(std::abs(slam.pose().pose.x), 1.0);
  EXPECT_TRUE(slam.add_external_pose({1000, {0.0, 0.0, 0.0}}));
  EXPECT_FALSE(slam.add_external_pose({2000, {4e27, 0.0, 0.0}}));
}

TEST(Plausibility, BridgeDropsNonFiniteAndAbsurdValuesFromThePico) {
  LcmBus bus("memq://");
  firmware::BridgeCore core(bus, [](const uint8_t*, std::size_t) { return true; });
  std::vector<float> xs;
  int vels = 0, imus = 0;
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kOdometry,
                                         [&](const mbot_lcm_msgs::pose2D_t& p) { xs.push_back(p.x); });
  bus.subscribe<mbot_lcm_msgs::twist2D_t>(channels::kVel, [&](const mbot_lcm_msgs::twist2D_t&) { ++vels; });
  bus.subscribe<mbot_lcm_msgs::mbot_imu_t>(channels::kImu, [&](const mbot_lcm_msgs::mbot_imu_t&) { ++imus; });
  uint8_t buf[128];
  auto send = [&](uint16_t topic, const auto& msg) {
    const std::size_t n = protocol::encode_message_frame(topic, msg, buf, sizeof buf);
    core.on_serial_bytes(buf, n);
  };
  for (float x : {kNaN, kInf, -kInf, 1e30f, 0.5f}) send(protocol::kTopicOdometry, pose(x, 0.0));
  send(protocol::kTopicOdometry, pose(0.0, 0.0, kNaN));
  mbot_lcm_msgs::twist2D_t v{};
  v.wz = kNaN;
  send(protocol::kTopicVel, v);
  v.wz = 0.0f;
  v.vx = 1e9f;
  send(protocol::kTopicVel, v);
  v.vx = 0.3f;
  send(protocol::kTopicVel, v);
  mbot_lcm_msgs::mbot_imu_t imu{};
  imu.gyro[2] = kInf;
  send(protocol::kTopicImu, imu);
  imu.gyro[2] = 0.1f;
  send(protocol::kTopicImu, imu);
  while (bus.handle_timeout(0) > 0) {
  }
  ASSERT_EQ(xs.size(), 1u);
  EXPECT_EQ(xs[0], 0.5f);
  EXPECT_EQ(vels, 1);
  EXPECT_EQ(imus, 1);
  EXPECT_EQ(core.counters().implausible_in, 8u);
  EXPECT_NE(core.counters_line().find("implausible_in=8"), std::string::npos);
}
