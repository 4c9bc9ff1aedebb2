// Stamps near INT64_MIN / INT64_MAX (hostile or corrupt messages) must not overflow the
// microsecond arithmetic: the sanitizer build aborts on signed overflow, and in Release it is
// undefined behaviour that wraps into wrong decisions.
#include <gtest/gtest.h>

#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/timestamp_t.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

#include "common/pose2d.hpp"
#include "common/time.hpp"
#include "motion/motion_node.hpp"
#include "slam/laser_scan.hpp"
#include "slam/slam_system.hpp"

using namespace botlab;

namespace {
constexpr int64_t kMin = std::numeric_limits<int64_t>::min();
constexpr int64_t kMax = std::numeric_limits<int64_t>::max();

mbot_lcm_msgs::pose2D_t pose_at(int64_t utime, double x) {
  mbot_lcm_msgs::pose2D_t p{};
  p.utime = utime;
  p.x = static_cast<float>(x);
  return p;
}
}  // namespace

TEST(UtimeOverflow, SpanIsExactForRealStampsAndFiniteForExtremes) {
  EXPECT_EQ(span_us(1'700'000'000'000'000, 1'700'000'000'123'457), 123'457.0);
  EXPECT_EQ(span_us(5, 2), -3.0);
  EXPECT_GT(span_us(kMin, kMax), 1.8e19);
  EXPECT_LT(span_us(kMax, kMin), -1.8e19);
}

TEST(UtimeOverflow, MotionNodeOdometryAtExtremeStamps) {
  motion::MotionNode node;
  node.on_timesync(mbot_lcm_msgs::timestamp_t{}, 1);
  // The sequence of the fault report, then both ends of the range.
  for (int64_t t : {int64_t{-7'000'000'000'000'000'000}, int64_t{0}, int64_t{7'000'000'000'000'000'000}, kMin, kMax,
                    kMin + 1, kMax}) {
    node.on_odometry(pose_at(t, 1.0), 10);
    node.on_slam_pose(pose_at(t, 2.0), 10);
    const auto pose = node.current_pose(10);
    ASSERT_TRUE(pose.has_value());
    EXPECT_TRUE(std::isfinite(pose->x));
    const auto cmd = node.tick(10);
    ASSERT_TRUE(cmd.has_value());
  }
  // A SLAM pose received at INT64_MIN "now" and a query at INT64_MAX: stale, not an overflow.
  node.on_slam_pose(pose_at(0, 2.0), kMin);
  EXPECT_FALSE(node.using_slam(kMax));
}

TEST(UtimeOverflow, PoseBufferFarQueriesAreOutsideTheBuffer) {
  PoseBuffer buf;
  ASSERT_TRUE(buf.add({7'000'000'000'000'000'000, {1.0, 0.0, 0.0}}));
  // front - t overflows without care and wraps negative, "within the gap".
  EXPECT_FALSE(buf.at(-7'000'000'000'000'000'000, 100'000).has_value());
  EXPECT_FALSE(buf.at(kMin, 100'000).has_value());
  PoseBuffer low;
  ASSERT_TRUE(low.add({-7'000'000'000'000'000'000, {1.0, 0.0, 0.0}}));
  EXPECT_FALSE(low.at(7'000'000'000'000'000'000, 100'000).has_value());
  EXPECT_FALSE(low.at(kMax, 100'000).has_value());
  // Two poses far apart: the gap between them is too big to interpolate across.
  ASSERT_TRUE(low.add({7'000'000'000'000'000'000, {2.0, 0.0, 0.0}}));
  EXPECT_FALSE(low.at(0, 100'000).has_value());
  EXPECT_FALSE(low.at(0, kMax / 2).has_value());
}

TEST(UtimeOverflow, InterpolateAcrossTheWholeRange) {
  const StampedPose a{-7'000'000'000'000'000'000, {0.0, 0.0, 0.0}};
  const StampedPose b{7'000'000'000'000'000'000, {2.0, 0.0, 0.0}};
  const Pose2D mid = interpolate(a, b, 0);
  EXPECT_NEAR(mid.x, 1.0, 1e-9);
  const Pose2D end = interpolate({kMin, {0.0, 0.0, 0.0}}, {kMax, {2.0, 0.0, 0.0}}, kMax);
  EXPECT_NEAR(end.x, 2.0, 1e-9);
}

TEST(UtimeOverflow, LidarRayTimesFarFromTheScanStamp) {
  mbot_lcm_msgs::lidar_t msg{};
  msg.utime = kMin;
  msg.num_ranges = 2;
  msg.ranges = {1.0f, 1.0f};
  msg.thetas = {0.0f, 0.1f};
  msg.times = {kMax - 1, kMax};
  msg.intensities = {0.0f, 0.0f};
  int64_t bad = 0;
  const slam::LaserScan scan = slam::scan_from_lcm(msg, &bad);
  EXPECT_EQ(bad, 1);
  EXPECT_TRUE(scan.times.empty());
  EXPECT_EQ(scan.ranges.size(), 2u);
}

TEST(UtimeOverflow, SlamSystemSurvivesExtremeOdometryAndScanStamps) {
  slam::SlamParams params;
  params.filter.num_particles = 50;
  slam::SlamSystem slam(params, slam::Mode::kFullSlam);
  for (int64_t t : {kMin, int64_t{-7'000'000'000'000'000'000}, int64_t{0}, int64_t{7'000'000'000'000'000'000}, kMax}) {
    slam.add_odometry({t, {0.0, 0.0, 0.0}});
    slam::LaserScan scan;
    scan.utime = t;
    scan.ranges = {1.0f, 1.0f, 1.0f};
    scan.thetas = {0.0f, 1.0f, 2.0f};
    slam.process_scan(scan);
  }
  EXPECT_TRUE(std::isfinite(slam.pose().pose.x));
}
