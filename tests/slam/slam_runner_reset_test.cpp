// MBOT_SYSTEM_RESET as mbot_slam handles it (SlamRunner::reset, docs/protocol.md §2): which map
// each mode keeps, when the pose restarts, when SLAM relocalizes, and what is refused.
#include <gtest/gtest.h>

#include <algorithm>

#include "slam/slam_runner.hpp"
#include "synthetic_world.hpp"

namespace botlab::slam {
namespace {

constexpr double kCell = 0.05;

bool blank(const OccupancyGrid& map) {
  return std::all_of(map.cells().begin(), map.cells().end(), [](int8_t c) { return c == 0; });
}

// A runner in full SLAM that has mapped a few seconds of the synthetic room.
SlamRunner mapped_runner(const testing::SyntheticLog& log, double seconds) {
  SlamRunner runner(testing::world_slam_params(kCell, 100), Mode::kFullSlam);
  runner.slam().set_initial_pose(log.truth.front().pose);
  size_t oi = 0;
  for (const LaserScan& scan : log.scans) {
    if (scan.end_time() > log.scans.front().end_time() + static_cast<int64_t>(seconds * 1e6)) break;
    while (oi < log.odometry.size() && log.odometry[oi].utime <= scan.end_time() + 20000) {
      runner.slam().add_odometry(log.odometry[oi++]);
    }
    runner.slam().process_scan(scan);
  }
  return runner;
}

class SlamReset : public ::testing::Test {
 protected:
  OccupancyGrid world = testing::make_world(kCell);
  testing::SyntheticLog log = testing::make_log(world, testing::SyntheticOptions{});
};

TEST_F(SlamReset, LocalizationWithoutAnyMapIsRefused) {
  SlamRunner runner(testing::world_slam_params(kCell, 100), Mode::kFullSlam);
  const auto r = runner.reset(Mode::kLocalizationOnly, false, nullptr, nullptr, true);
  EXPECT_FALSE(r.accepted);
  EXPECT_FALSE(r.refusal.empty());
  EXPECT_EQ(runner.slam().mode(), Mode::kFullSlam);
}

TEST_F(SlamReset, LocalizationRelocalizesOnTheMapBuiltSoFar) {
  SlamRunner runner = mapped_runner(log, 6.0);
  const OccupancyGrid built = runner.slam().map();
  ASSERT_FALSE(blank(built));
  const auto r = runner.reset(Mode::kLocalizationOnly, false, nullptr, nullptr, true);
  ASSERT_TRUE(r.accepted);
  EXPECT_TRUE(r.relocalizing);
  EXPECT_EQ(runner.slam().mode(), Mode::kLocalizationOnly);
  EXPECT_EQ(runner.slam().map().cells(), built.cells());
  EXPECT_FALSE(runner.slam().started()) << "the pose starts anew";
}

TEST_F(SlamReset, WithoutRelocalizeOnResetLocalizationStartsAtTheOrigin) {
  SlamRunner runner = mapped_runner(log, 6.0);
  const auto r = runner.reset(Mode::kLocalizationOnly, false, nullptr, nullptr, false);
  ASSERT_TRUE(r.accepted);
  EXPECT_FALSE(r.relocalizing);
  EXPECT_FALSE(blank(runner.slam().map()));
}

TEST_F(SlamReset, RetainingThePoseNeverRelocalizes) {
  SlamRunner runner = mapped_runner(log, 6.0);
  const OccupancyGrid built = runner.slam().map();
  const auto r = runner.reset(Mode::kLocalizationOnly, true, nullptr, nullptr, true);
  ASSERT_TRUE(r.accepted);
  EXPECT_FALSE(r.relocalizing);
  EXPECT_EQ(runner.slam().map().cells(), built.cells());
}

TEST_F(SlamReset, FullSlamKeepsTheMapOnlyWithThePose) {
  SlamRunner kept = mapped_runner(log, 6.0);
  const OccupancyGrid built = kept.slam().map();
  ASSERT_TRUE(kept.reset(Mode::kFullSlam, true, nullptr, nullptr, true).accepted);
  EXPECT_EQ(kept.slam().map().cells(), built.cells());
  SlamRunner anew = mapped_runner(log, 6.0);
  const auto r = anew.reset(Mode::kFullSlam, false, nullptr, nullptr, true);
  ASSERT_TRUE(r.accepted);
  EXPECT_FALSE(r.relocalizing) << "a new map from the origin: nothing to relocalize on";
  EXPECT_TRUE(blank(anew.slam().map()));
}

TEST_F(SlamReset, ANewMapReplacesTheBuiltOneAndAGivenMapServesWhenNoneWasBuilt) {
  SlamRunner runner = mapped_runner(log, 6.0);
  ASSERT_TRUE(runner.reset(Mode::kLocalizationOnly, false, &world, nullptr, true).accepted);
  EXPECT_EQ(runner.slam().map().cells(), world.cells());
  SlamRunner fresh(testing::world_slam_params(kCell, 100), Mode::kIdle);
  const auto r = fresh.reset(Mode::kLocalizationOnly, false, nullptr, &world, true);
  ASSERT_TRUE(r.accepted);
  EXPECT_TRUE(r.relocalizing);
  EXPECT_EQ(fresh.slam().map().cells(), world.cells());
}

TEST_F(SlamReset, AfterTheResetTheNextScansRelocalize) {
  SlamRunner runner = mapped_runner(log, 6.0);
  ASSERT_TRUE(runner.reset(Mode::kLocalizationOnly, false, nullptr, nullptr, true).accepted);
  size_t oi = 0;
  bool relocalizing = false;
  for (const LaserScan& scan : log.scans) {
    if (scan.end_time() <= log.scans.front().end_time() + 6'000'000) continue;
    while (oi < log.odometry.size() && log.odometry[oi].utime <= scan.end_time() + 20000) {
      runner.slam().add_odometry(log.odometry[oi++]);
    }
    if (runner.slam().process_scan(scan)) {
      relocalizing = runner.slam().relocalizing();
      break;
    }
  }
  EXPECT_TRUE(relocalizing);
  EXPECT_GE(runner.slam().particles().size(), 1000u) << "relocalization spreads its many particles";
}

}  // namespace
}  // namespace botlab::slam
