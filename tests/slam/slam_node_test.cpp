// SlamNode: what the live mbot_slam publishes when, and how it answers MBOT_SYSTEM_RESET, fed
// the synthetic room's log as LCM messages (no bus, no clock: the test gives the time).
#include <gtest/gtest.h>

#include "common/conversions.hpp"
#include "slam/slam_node.hpp"
#include "synthetic_world.hpp"

namespace botlab::slam {
namespace {

constexpr double kCell = 0.05;
using testing::to_lidar;

/// Feeds the first `seconds` of the log (each scan after the odometry up to 20 ms past its end),
/// ticking the node at each scan's time; returns every output gathered.
std::vector<SlamNodeOutput> feed(SlamNode& node, const testing::SyntheticLog& log, double seconds) {
  std::vector<SlamNodeOutput> outs;
  size_t oi = 0;
  const int64_t t0 = log.scans.front().end_time();
  for (const LaserScan& scan : log.scans) {
    if (scan.end_time() - t0 > static_cast<int64_t>(seconds * 1e6)) break;
    while (oi < log.odometry.size() && log.odometry[oi].utime <= scan.end_time() + 20000) {
      node.on_odometry(to_lcm(log.odometry[oi].pose, log.odometry[oi].utime), log.odometry[oi].utime);
      ++oi;
    }
    node.on_lidar(to_lidar(scan), scan.end_time() + 20000);
    node.tick(scan.end_time() + 20000);
    outs.push_back(node.take_output());
  }
  return outs;
}

class SlamNodeTest : public ::testing::Test {
 protected:
  OccupancyGrid world = testing::make_world(kCell);
  testing::SyntheticLog log = testing::make_log(world, testing::SyntheticOptions{});
  SlamParams params = testing::world_slam_params(kCell, 100);
};

TEST_F(SlamNodeTest, PublishesPoseParticlesStatusAndMapOnTheirOwnClocks) {
  SlamNode node(params, Mode::kFullSlam, {}, std::nullopt);
  node.runner().slam().set_initial_pose(log.truth.front().pose);
  const auto outs = feed(node, log, 5.0);
  int poses = 0, particles = 0, statuses = 0, maps = 0;
  for (const auto& o : outs) {
    poses += static_cast<int>(o.poses.size());
    particles += static_cast<int>(o.particles.size());
    statuses += o.status ? 1 : 0;
    maps += o.map ? 1 : 0;
    if (!o.particles.empty()) {
      EXPECT_EQ(o.particles.back().num_particles, 100);
    }
  }
  EXPECT_EQ(poses, node.slam().counters().updates);  // one SLAM_POSE per update
  EXPECT_EQ(particles, poses);
  EXPECT_GE(statuses, 4);  // every second over ~5 s
  EXPECT_LE(statuses, 6);
  const int expected_maps = static_cast<int>(5.0 / params.map_publish_period);
  EXPECT_GE(maps, expected_maps - 1);
  EXPECT_LE(maps, expected_maps + 1);
}

TEST_F(SlamNodeTest, MappingOnlyNeverPublishesTheSlamPoseItReads) {
  SlamNode node(params, Mode::kMappingOnly, {}, std::nullopt);
  size_t ti = 0;
  for (const LaserScan& scan : log.scans) {
    if (scan.end_time() - log.scans.front().end_time() > 3'000'000) break;
    while (ti < log.truth.size() && log.truth[ti].utime <= scan.end_time() + 20000) {
      node.on_mapping_pose(to_lcm(log.truth[ti].pose, log.truth[ti].utime), log.truth[ti].utime);
      ++ti;
    }
    node.on_lidar(to_lidar(scan), scan.end_time() + 20000);
    node.tick(scan.end_time() + 20000);
    EXPECT_TRUE(node.take_output().poses.empty());
  }
  EXPECT_GT(node.slam().counters().updates, 10) << "the poses it read were used";
}

TEST_F(SlamNodeTest, ResetsAreRefusedAndCountedForAnUnknownModeOrAnUnreadableMap) {
  SlamNode node(params, Mode::kFullSlam, {}, std::nullopt);
  mbot_lcm_msgs::mbot_slam_reset_t m;
  m.slam_mode = 7;
  node.on_reset(m, nullptr, "");
  m.slam_mode = 2;
  m.slam_map_location = "/nonexistent.map";
  node.on_reset(m, nullptr, "cannot open /nonexistent.map");
  EXPECT_EQ(node.resets_rejected(), 2);
  EXPECT_EQ(node.slam().mode(), Mode::kFullSlam);
  const SlamNodeOutput out = node.take_output();
  ASSERT_EQ(out.log.size(), 2u);
  EXPECT_NE(out.log[1].find("nonexistent"), std::string::npos);
}

TEST_F(SlamNodeTest, AnAcceptedResetSwitchesTheModeAndPublishesTheStatusAtOnce) {
  SlamNodeOptions o;
  o.map_path = "given.map";
  SlamNode node(params, Mode::kIdle, o, world);
  node.tick(1'000'000);
  ASSERT_TRUE(node.take_output().status);
  node.tick(1'100'000);
  EXPECT_FALSE(node.take_output().status) << "not before a second";
  mbot_lcm_msgs::mbot_slam_reset_t m;
  m.slam_mode = 2;  // localization on the map given
  m.retain_pose = 1;
  node.on_reset(m, nullptr, "");
  EXPECT_EQ(node.slam().mode(), Mode::kLocalizationOnly);
  node.tick(1'200'000);
  const SlamNodeOutput out = node.take_output();
  ASSERT_TRUE(out.status);
  EXPECT_EQ(out.status->slam_mode, 2);
  EXPECT_EQ(out.status->map_path, "given.map");
  EXPECT_TRUE(out.map) << "a mode with a map publishes it";
  // A reset naming a new map: the status names it.
  m.slam_map_location = "new.map";
  node.on_reset(m, &world, "");
  node.tick(1'300'000);
  EXPECT_EQ(node.take_output().status->map_path, "new.map");
  EXPECT_EQ(node.resets_rejected(), 0);
}

}  // namespace
}  // namespace botlab::slam
