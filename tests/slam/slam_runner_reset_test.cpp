// MBOT_SYSTEM_RESET as mbot_slam handles it (SlamRunner::reset, docs/protocol.md §2): which map
// each mode keeps, when the pose restarts, when SLAM relocalizes, and what is refused.
#include <gtest/gtest.h>

#include "slam/slam_runner.hpp"
#include "synthetic_world.hpp"

namespace botlab::slam {
namespace {

constexpr double kCell = 0.05;

using testing::blank;

constexpr int64_t kMapped = 6'000'000;  // µs of the log mapped before each reset

// A runner in full SLAM that has mapped the first kMapped of the synthetic room's log;
// `odometry`: where the log's odometry stands afterwards.
SlamRunner mapped_runner(const testing::SyntheticLog& log, size_t& odometry) {
  SlamRunner runner(testing::world_slam_params(kCell, 100), Mode::kFullSlam);
  runner.slam().set_initial_pose(log.truth.front().pose);
  const int64_t t0 = log.scans.front().end_time();
  testing::feed(runner.slam(), log, t0, t0 + kMapped + 1, odometry);
  return runner;
}

SlamRunner mapped_runner(const testing::SyntheticLog& log) {
  size_t odometry = 0;
  return mapped_runner(log, odometry);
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
  SlamRunner runner = mapped_runner(log);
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
  SlamRunner runner = mapped_runner(log);
  const auto r = runner.reset(Mode::kLocalizationOnly, false, nullptr, nullptr, false);
  ASSERT_TRUE(r.accepted);
  EXPECT_FALSE(r.relocalizing);
  EXPECT_FALSE(blank(runner.slam().map()));
}

TEST_F(SlamReset, RetainingThePoseNeverRelocalizes) {
  SlamRunner runner = mapped_runner(log);
  const OccupancyGrid built = runner.slam().map();
  const auto r = runner.reset(Mode::kLocalizationOnly, true, nullptr, nullptr, true);
  ASSERT_TRUE(r.accepted);
  EXPECT_FALSE(r.relocalizing);
  EXPECT_EQ(runner.slam().map().cells(), built.cells());
}

TEST_F(SlamReset, FullSlamKeepsTheMapOnlyWithThePose) {
  SlamRunner kept = mapped_runner(log);
  const OccupancyGrid built = kept.slam().map();
  ASSERT_TRUE(kept.reset(Mode::kFullSlam, true, nullptr, nullptr, true).accepted);
  EXPECT_EQ(kept.slam().map().cells(), built.cells());
  SlamRunner anew = mapped_runner(log);
  const auto r = anew.reset(Mode::kFullSlam, false, nullptr, nullptr, true);
  ASSERT_TRUE(r.accepted);
  EXPECT_FALSE(r.relocalizing) << "a new map from the origin: nothing to relocalize on";
  EXPECT_TRUE(blank(anew.slam().map()));
}

TEST_F(SlamReset, ANewMapReplacesTheBuiltOneAndAGivenMapServesWhenNoneWasBuilt) {
  SlamRunner runner = mapped_runner(log);
  ASSERT_TRUE(runner.reset(Mode::kLocalizationOnly, false, &world, nullptr, true).accepted);
  EXPECT_EQ(runner.slam().map().cells(), world.cells());
  SlamRunner fresh(testing::world_slam_params(kCell, 100), Mode::kIdle);
  const auto r = fresh.reset(Mode::kLocalizationOnly, false, nullptr, &world, true);
  ASSERT_TRUE(r.accepted);
  EXPECT_TRUE(r.relocalizing);
  EXPECT_EQ(fresh.slam().map().cells(), world.cells());
}

TEST_F(SlamReset, AfterTheResetTheNextScansRelocalize) {
  size_t odometry = 0;
  SlamRunner runner = mapped_runner(log, odometry);
  ASSERT_TRUE(runner.reset(Mode::kLocalizationOnly, false, nullptr, nullptr, true).accepted);
  // The next scan that gives a pose (of the next second, fewer than relocalization's 5 updates).
  const int64_t from = log.scans.front().end_time() + kMapped + 1;
  int poses = 0;
  for (int64_t t = from; t < from + 1'000'000 && poses == 0; t += 50'000) {
    poses = testing::feed(runner.slam(), log, t, t + 50'000, odometry);
  }
  ASSERT_EQ(poses, 1);
  EXPECT_TRUE(runner.slam().relocalizing());
  EXPECT_GE(runner.slam().particles().size(), 1000u) << "relocalization spreads its many particles";
}

}  // namespace
}  // namespace botlab::slam
