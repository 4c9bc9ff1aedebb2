// SLAM state that survives kill -9 (slam/checkpoint.hpp): the checkpoint file is written
// atomically and read back exactly; a SlamSystem resumed from it (its map, its pose moved on by
// the odometry since) continues in the frame of the run that wrote it, after scans were lost.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "slam/checkpoint.hpp"
#include "slam/slam_system.hpp"
#include "synthetic_world.hpp"

namespace botlab::slam {
namespace {

namespace fs = std::filesystem;

fs::path state_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() / ("botlab_checkpoint_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

SlamParams params() { return testing::world_slam_params(0.05, 100); }

void feed(SlamSystem& slam, const testing::SyntheticLog& log, size_t& oi, const LaserScan& scan) {
  while (oi < log.odometry.size() && log.odometry[oi].utime <= scan.end_time() + 20'000) slam.add_odometry(log.odometry[oi++]);
  slam.process_scan(scan);
}

}  // namespace

TEST(Checkpoint, RoundTripAndAtomicReplace) {
  const fs::path dir = state_dir("roundtrip");
  EXPECT_FALSE(load_checkpoint(dir.string()).has_value());
  Checkpoint c;
  c.pose = {1'700'000'000'123'456, {1.25, -0.5, 0.75}};
  c.odometry = {3.0, 2.0, -1.0};
  c.map = OccupancyGrid(30, 20, 0.05, -1.0, -0.5, -3);
  c.map(29, 19) = 127;
  save_checkpoint(dir.string(), c);
  // A torn temporary file of a later checkpoint (killed while writing) changes nothing.
  std::ofstream(checkpoint_path(dir.string()) + ".tmp") << "botlab-slam-checkpoint 1 garbage";
  const auto back = load_checkpoint(dir.string());
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->pose.utime, c.pose.utime);
  EXPECT_NEAR(back->pose.pose.x, 1.25, 1e-9);
  EXPECT_NEAR(back->odometry.theta, -1.0, 1e-9);
  EXPECT_EQ(back->map.cells(), c.map.cells());
  EXPECT_EQ(back->map.width(), 30);
  std::ofstream(checkpoint_path(dir.string())) << "something else\n";
  EXPECT_THROW(load_checkpoint(dir.string()), CheckpointError);
  fs::remove_all(dir);
}

TEST(Checkpoint, ResumedSlamContinuesInTheSameFrame) {
  const OccupancyGrid world = testing::make_world(0.05);
  testing::SyntheticOptions o;
  o.duration = 12.0;
  o.still_time = 0.5;
  o.rays = 180;
  const testing::SyntheticLog log = testing::make_log(world, o);
  const size_t kill_at = 30, restart_at = 40;  // ~1.4 s of scans lost in between
  // The first run's frame is not the odometry's (as when it was started with --initial-pose), so
  // that a restart without the checkpoint, which starts at the odometry pose, is told apart.
  SlamSystem a(params(), Mode::kFullSlam);
  a.set_initial_pose({0.8, -0.6, 0.5});
  size_t oi = 0;
  Checkpoint ck;
  std::vector<StampedPose> a_poses;
  for (size_t k = 0; k < log.scans.size(); ++k) {
    feed(a, log, oi, log.scans[k]);
    a_poses.push_back(a.pose());
    if (k == kill_at) ck = {a.pose(), a.odometry_at_pose().pose, a.map()};
  }
  const fs::path dir = state_dir("resume");
  save_checkpoint(dir.string(), ck);
  const auto loaded = load_checkpoint(dir.string());
  ASSERT_TRUE(loaded.has_value());
  SlamSystem b(params(), Mode::kFullSlam);
  b.set_map(loaded->map);
  b.resume_from(loaded->pose.pose, loaded->odometry);
  SlamSystem fresh(params(), Mode::kFullSlam);  // what a restart without the checkpoint does
  size_t ob = 0, of = 0;
  while (ob < log.odometry.size() && log.odometry[ob].utime < log.scans[restart_at].start_time() - 100'000) ++ob;
  of = ob;
  double worst = 0.0, fresh_first = 0.0;
  for (size_t k = restart_at; k < log.scans.size(); ++k) {
    feed(b, log, ob, log.scans[k]);
    feed(fresh, log, of, log.scans[k]);
    ASSERT_EQ(b.pose().utime, a_poses[k].utime);
    worst = std::max(worst, distance(b.pose().pose, a_poses[k].pose));
    if (k == restart_at) fresh_first = distance(fresh.pose().pose, a_poses[k].pose);
  }
  EXPECT_LT(worst, 0.15) << "the resumed run left the old frame";
  EXPECT_GT(fresh_first, 0.3) << "the test does not tell frames apart";
  std::printf("[ figures ] resumed after %zu lost scans: worst distance to the uninterrupted run %.3f m (fresh start: %.3f m off)\n",
              restart_at - kill_at, worst, fresh_first);
  fs::remove_all(dir);
}

}  // namespace botlab::slam
