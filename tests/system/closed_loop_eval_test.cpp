// The closed-loop evaluation (evaluation/closed_loop_eval.hpp) on small hand-made worlds and logs:
// reachable free space stops at walls, coverage compares grids of different geometry, the run
// summary reads statuses, poses and maps from a log, and bad input is an error, not a crash.
#include <gtest/gtest.h>

#include <mbot_lcm_msgs/exploration_status_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/channels.hpp"
#include "common/lcm_log.hpp"
#include "common/map_file.hpp"
#include "evaluation/closed_loop_eval.hpp"

using namespace botlab;
using namespace botlab::evaluation;
using mbot_lcm_msgs::exploration_status_t;

namespace {

/// A 2 m x 1 m world at 0.05 m: an outer wall, a wall at x = 1 m splitting it into two rooms,
/// free space outside the outer wall too (as sim ground truth has a free margin).
OccupancyGrid two_rooms(bool door) {
  OccupancyGrid g(50, 30, 0.05, -0.25, -0.25, -127);  // x in [-0.25, 2.25), y in [-0.25, 1.25)
  auto wall = [&](int x, int y) { g(x, y) = 127; };
  for (int x = 5; x <= 45; ++x) wall(x, 5), wall(x, 25);
  for (int y = 5; y <= 25; ++y) wall(5, y), wall(45, y), wall(25, y);
  if (door) g(25, 15) = -127;
  return g;
}

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("botlab_cleval_" + std::to_string(getpid()) + "_" + name);
}

mbot_lcm_msgs::pose2D_t pose(int64_t utime, double x, double y) {
  mbot_lcm_msgs::pose2D_t p{};
  p.utime = utime;
  p.x = static_cast<float>(x);
  p.y = static_cast<float>(y);
  return p;
}

exploration_status_t status(int64_t utime, int8_t state, int8_t code) {
  exploration_status_t s{};
  s.utime = utime;
  s.state = state;
  s.status = code;
  return s;
}

}  // namespace

TEST(ReachableFreeSpace, StopsAtWallsAndPassesDoors) {
  const OccupancyGrid closed = two_rooms(false);
  const auto left = reachable_free_space(closed, {0.5, 0.5});
  // Inside the left room: cells 6..24 x 6..24 = 19 x 19.
  EXPECT_EQ(std::count(left.begin(), left.end(), 1), 19 * 19);
  EXPECT_EQ(left[closed.index(10, 10)], 1);
  EXPECT_EQ(left[closed.index(30, 10)], 0);  // right room
  EXPECT_EQ(left[closed.index(0, 0)], 0);    // outside the outer wall
  const OccupancyGrid open = two_rooms(true);
  const auto both = reachable_free_space(open, {0.5, 0.5});
  EXPECT_EQ(std::count(both.begin(), both.end(), 1), 2 * 19 * 19 + 1);
}

TEST(ReachableFreeSpace, StartMustBeFreeAndInside) {
  const OccupancyGrid g = two_rooms(false);
  EXPECT_THROW(reachable_free_space(g, {1.0, 0.5}), EvaluationError);   // on the middle wall
  EXPECT_THROW(reachable_free_space(g, {9.0, 0.5}), EvaluationError);   // outside the grid
  EXPECT_THROW(reachable_free_space(OccupancyGrid{}, {0.0, 0.0}), EvaluationError);
}

TEST(Coverage, ComparesGridsOfDifferentGeometry) {
  const OccupancyGrid truth = two_rooms(true);
  // A SLAM-like map: 0.025 m cells, another origin, everything left of x = 1.0 m free,
  // right of it unknown, plus an occupied strip over part of the left room.
  OccupancyGrid slam(200, 200, 0.025, -2.0, -2.0, 0);
  for (int y = 0; y < slam.height(); ++y) {
    for (int x = 0; x < slam.width(); ++x) {
      const Point2 c = slam.cell_center(x, y);
      if (c.x < 1.0) slam(x, y) = -50;
      if (c.x > 0.0 && c.x < 0.1 && c.y > 0.0 && c.y < 1.0) slam(x, y) = 60;
    }
  }
  const Coverage cov = compute_coverage(truth, {0.5, 0.5}, slam);
  EXPECT_EQ(cov.reachable_cells, 2 * 19 * 19 + 1);
  // The left room (19 x 19) is observed, the door cell at x = 1.0..1.05 is not (centre 1.025).
  EXPECT_EQ(cov.observed_cells, 19 * 19);
  // Left room columns 6 and 7 (centres 0.075, 0.125): column 6 lies in the occupied strip.
  EXPECT_EQ(cov.explored_cells, 19 * 19 - 19);
  EXPECT_NEAR(cov.explored_share, (19.0 * 19 - 19) / (2 * 19 * 19 + 1), 1e-12);
  EXPECT_NEAR(cov.reachable_area_m2, cov.reachable_cells * 0.0025, 1e-12);
  // A SLAM map that covers none of the world explores nothing.
  const OccupancyGrid far(10, 10, 0.025, 50.0, 50.0, -100);
  EXPECT_EQ(compute_coverage(truth, {0.5, 0.5}, far).explored_cells, 0);
}

TEST(RunSummary, ReadsALogAndEvaluatesTheTargets) {
  const auto path = temp_path("run.lcm");
  const OccupancyGrid truth = two_rooms(false);
  OccupancyGrid slam(100, 60, 0.025, -0.25, -0.25, -30);  // everything free
  {
    LogWriter w(path.string());
    int64_t t = 1'000'000;
    w.write_message(t, channels::kTruePose, pose(t, 0.5, 0.5));
    w.write_message(t, channels::kExplorationStatus,
                    status(t, exploration_status_t::STATE_INITIALIZING, exploration_status_t::STATUS_IN_PROGRESS));
    t += 2'000'000;
    w.write_message(t, channels::kExplorationStatus,
                    status(t, exploration_status_t::STATE_EXPLORING_MAP, exploration_status_t::STATUS_IN_PROGRESS));
    for (int i = 1; i <= 10; ++i) {
      t += 100'000;
      w.write_message(t, channels::kTruePose, pose(t, 0.5 + 0.05 * i, 0.5));
      w.write_message(t, channels::kSlamPose, pose(t, 0.5 + 0.05 * i, 0.51));
    }
    const char junk[3] = {1, 2, 3};
    w.write(t, channels::kTruePose, junk, sizeof junk);  // undecodable: counted, ignored
    w.write_message(t, channels::kSlamMap, to_lcm(slam, t));
    for (int i = 1; i <= 10; ++i) {
      t += 100'000;
      w.write_message(t, channels::kTruePose, pose(t, 1.0 - 0.05 * i + (i == 10 ? 0.03 : 0.0), 0.5));
    }
    w.write_message(t, channels::kExplorationStatus,
                    status(t, exploration_status_t::STATE_COMPLETED_EXPLORATION, exploration_status_t::STATUS_COMPLETE));
    t += 100'000;
    w.write_message(t, channels::kTruePose, pose(t, 0.52, 0.5));  // the robot settles after COMPLETED
  }
  bool truncated = true;
  const RunSummary run = summarize_log(path.string(), &truncated, 3);
  EXPECT_FALSE(truncated);
  EXPECT_EQ(run.decode_failures, 1);
  EXPECT_TRUE(run.completed());
  EXPECT_FALSE(run.failed());
  EXPECT_EQ(run.slam_maps, 1);
  EXPECT_EQ(run.exploring_us, 3'000'000);
  EXPECT_EQ(run.completed_us, 5'000'000);
  ASSERT_TRUE(run.last_true);
  EXPECT_NEAR(run.last_true->pose.x, 0.52, 1e-6);  // the last pose even between strides
  EXPECT_EQ(run.true_path.size(), 8u);              // 22 poses, every 3rd
  ASSERT_TRUE(run.true_at_completed);
  EXPECT_NEAR(run.true_at_completed->pose.x, 0.52, 1e-6);

  const RunEvaluation ev = evaluate_run(run, truth);
  ASSERT_TRUE(ev.home_distance);
  EXPECT_NEAR(*ev.home_distance, 0.02, 1e-6);
  ASSERT_TRUE(ev.home_distance_at_completed);
  EXPECT_NEAR(*ev.home_distance_at_completed, 0.02, 1e-6);
  EXPECT_NEAR(ev.exploring_s, 2.0, 1e-9);
  EXPECT_NEAR(ev.total_s, 4.0, 1e-9);
  EXPECT_NEAR(ev.coverage.explored_share, 1.0, 1e-12);  // the left room, all free in the map
  EXPECT_TRUE(ev.passed());
  EXPECT_FALSE(evaluate_run(run, truth, Targets{0.95, 0.015}).passed());  // 2 cm > 1.5 cm
  EXPECT_FALSE(evaluate_run(run, truth, Targets{1.01, 0.05}).passed());

  // Cut the log in the middle of an event: what was read is kept and the tail reported.
  const auto cut = temp_path("cut.lcm");
  std::filesystem::copy_file(path, cut, std::filesystem::copy_options::overwrite_existing);
  // The last event is a TRUE_POSE (28-byte header + 9-byte channel + 28-byte pose2D_t = 65 bytes):
  // cut it off and 7 bytes of the COMPLETED status before it.
  std::filesystem::resize_file(cut, std::filesystem::file_size(path) - 65 - 7);
  bool cut_truncated = false;
  const RunSummary partial = summarize_log(cut.string(), &cut_truncated);
  EXPECT_TRUE(cut_truncated);
  EXPECT_FALSE(partial.completed());
  EXPECT_FALSE(evaluate_run(partial, truth).passed());
  std::filesystem::remove(path);
  std::filesystem::remove(cut);
}

TEST(RunSummary, MissingDataIsAnError) {
  EXPECT_THROW(summarize_log("/nonexistent/botlab/run.lcm"), LogError);
  const OccupancyGrid truth = two_rooms(false);
  RunSummary empty;
  EXPECT_THROW(evaluate_run(empty, truth), EvaluationError);
  RunRecorder rec;
  LogEvent ev;
  ev.channel = channels::kTruePose;
  const auto buf = encode_message(pose(1, 0.5, 0.5));
  ev.data = buf;
  rec.add(ev);
  EXPECT_THROW(evaluate_run(rec.summary(), truth), EvaluationError);  // no SLAM_MAP
  // A SLAM_MAP whose header does not match its cells is a counted drop.
  mbot_lcm_msgs::occupancy_grid_t bad = to_lcm(OccupancyGrid(4, 4, 0.05, 0, 0), 2);
  bad.width = -3;
  ev.channel = channels::kSlamMap;
  ev.data = encode_message(bad);
  rec.add(ev);
  EXPECT_EQ(rec.summary().decode_failures, 1);
  EXPECT_FALSE(rec.summary().final_map);
  // NaN poses are dropped too.
  auto nan_pose = pose(3, 0.5, 0.5);
  nan_pose.x = std::nanf("");
  ev.channel = channels::kTruePose;
  ev.data = encode_message(nan_pose);
  rec.add(ev);
  EXPECT_EQ(rec.summary().decode_failures, 2);
  EXPECT_NEAR(rec.summary().last_true->pose.x, 0.5, 1e-6);
}

// The maze explorer's second part in a log: the teleport, the drive home after relocalization.
TEST(RunSummary, RecordsTheTeleportAndTheRelocalizationWindow) {
  RunRecorder rec;
  const auto add = [&rec](int64_t t, const char* channel, std::vector<uint8_t> data) {
    LogEvent ev;
    ev.timestamp = t;
    ev.channel = channel;
    ev.data = std::move(data);
    rec.add(ev);
  };
  add(100, channels::kTruePose, encode_message(pose(100, 0.0, 0.0)));
  add(200, channels::kExplorationStatus,
      encode_message(status(200, exploration_status_t::STATE_COMPLETED_EXPLORATION, exploration_status_t::STATUS_COMPLETE)));
  add(300, channels::kTruePose, encode_message(pose(300, 0.01, 0.0)));
  add(400, channels::kSimTeleport, encode_message(pose(400, 1.0, 1.0)));
  add(410, channels::kSimTeleport, encode_message(pose(410, 2.0, 2.0)));  // re-sent: the first counts
  add(500, channels::kTruePose, encode_message(pose(500, 1.0, 1.0)));
  add(600, channels::kExplorationStatus,
      encode_message(status(600, exploration_status_t::STATE_RETURNING_HOME, exploration_status_t::STATUS_IN_PROGRESS)));
  add(700, channels::kExplorationStatus,
      encode_message(status(700, exploration_status_t::STATE_COMPLETED_EXPLORATION, exploration_status_t::STATUS_COMPLETE)));
  const RunSummary& s = rec.summary();
  ASSERT_TRUE(s.teleported());
  EXPECT_EQ(s.teleported_us, 400);
  ASSERT_TRUE(s.teleport_target);
  EXPECT_DOUBLE_EQ(s.teleport_target->x, 1.0);
  ASSERT_TRUE(s.true_before_teleport);
  EXPECT_EQ(s.true_before_teleport->utime, 300);
  EXPECT_EQ(s.completed_us, 200);  // exploring's COMPLETED
  EXPECT_EQ(s.reloc_returning_us, 600);
  EXPECT_EQ(s.reloc_completed_us, 700);
  EXPECT_FALSE(s.relocalizing_at(300));  // the last truth before the teleport
  EXPECT_TRUE(s.relocalizing_at(301)) << "between it and the teleport the truth is interpolated across the jump";
  EXPECT_TRUE(s.relocalizing_at(400));
  EXPECT_TRUE(s.relocalizing_at(599));
  EXPECT_FALSE(s.relocalizing_at(600));
  EXPECT_FALSE(RunSummary{}.relocalizing_at(500));
}
