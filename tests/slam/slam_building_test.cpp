// Full SLAM at its defaults in a building larger than the map's starting grid: the simulated
// drive through sim::building_scenario (9 x 9 rooms, 41.4 m square, a 200 m route), fed message
// by message to the SlamRunner as a replay does, judged against TRUE_POSE and the world's walls.
// The map must grow to hold the whole building (nothing clipped) and the filter must hold on to
// the truth all the way.
#include <gtest/gtest.h>

#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <cstdio>

#include "sim/scenarios.hpp"
#include "slam/evaluation.hpp"
#include "slam/slam_runner.hpp"

namespace botlab::slam {
namespace {

struct BuildingRun {
  std::vector<StampedPose> truth;
  std::vector<StampedPose> estimate;
  OccupancyGrid map;
  SlamCounters counters;
  OccupancyGrid world;
};

BuildingRun run_building(int64_t seed) {
  const sim::Scenario scenario = sim::building_scenario(seed);
  SlamRunner runner(SlamParams{}, Mode::kFullSlam);
  BuildingRun run;
  const sim::OfflineResult r =
      sim::run_scenario(scenario, [&](int64_t t, const std::string& channel, const std::vector<uint8_t>& bytes) {
        if (channel == "LIDAR") {
          mbot_lcm_msgs::lidar_t m;
          if (m.decode(bytes.data(), 0, static_cast<int>(bytes.size())) >= 0) runner.on_lidar(m, t);
        } else if (channel == "MBOT_ODOMETRY") {
          mbot_lcm_msgs::pose2D_t m;
          if (m.decode(bytes.data(), 0, static_cast<int>(bytes.size())) >= 0) runner.on_odometry(m, t);
        } else if (channel == "TRUE_POSE") {
          mbot_lcm_msgs::pose2D_t m;
          if (m.decode(bytes.data(), 0, static_cast<int>(bytes.size())) >= 0) {
            run.truth.push_back({m.utime, {m.x, m.y, m.theta}});
          }
        }
      });
  runner.flush();
  EXPECT_TRUE(r.path_done);
  EXPECT_EQ(r.collisions, 0);
  run.estimate = runner.trajectory();
  run.map = runner.slam().map();
  run.counters = runner.slam().counters();
  run.world = scenario.world.ground_truth(0.05, 0.5);
  return run;
}

TEST(SlamBuilding, FullSlamAtDefaultsMapsABuildingLargerThanItsStartingGridWithoutClipping) {
  const BuildingRun run = run_building(1);
  ASSERT_GT(run.estimate.size(), 2000u);
  // The map grew from its 20 m x 20 m start to hold the building, and no ray was clipped.
  const SlamParams defaults;
  EXPECT_EQ(defaults.mapping.width_m, 20.0);
  EXPECT_GT(run.counters.map_growths, 0);
  EXPECT_EQ(run.counters.clipped_scans, 0);
  EXPECT_GE(run.map.width() * run.map.meters_per_cell(), 41.4);
  EXPECT_GE(run.map.height() * run.map.meters_per_cell(), 41.4);
  const PoseErrorReport e = pose_error(run.estimate, run.truth);
  const MapQuality q = map_quality(run.map, run.world);
  std::printf("building seed 1: %d poses, translation RMS %.3f m, max %.3f m; rotation RMS %.2f deg; map %d x %d cells, "
              "%lld growths; precision %.3f recall %.3f\n",
              e.translation.count, e.translation.rms, e.translation.max, e.rotation.rms * 180.0 / M_PI, run.map.width(),
              run.map.height(), static_cast<long long>(run.counters.map_growths), q.precision, q.recall);
  EXPECT_EQ(e.unmatched, 0);
  // Measured 0.061 m RMS, 0.14 m max, recall 0.79 (filter seeds 1-4: 0.061-0.131 m). Without the
  // limit on how far a match in a flat score landscape may move the prediction (scan_match.
  // max_correction_xy) it was 0.087-0.237 m. Not yet the 5 cm the building should get: without a
  // working pose graph the error of the first rooms stays in the map. With the matcher at the
  // sensor model's threshold it was 1.29 m RMS; with a clipped 20 m grid SLAM leaves the map and
  // diverges by metres.
  EXPECT_LT(e.translation.rms, 0.15);
  EXPECT_LT(e.translation.max, 0.5);
  EXPECT_GT(q.recall, 0.6);
}

}  // namespace
}  // namespace botlab::slam
