#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include <filesystem>

#include "common/grid_image.hpp"
#include "common/raycast.hpp"
#include "common/time.hpp"
#include "planning/exploration.hpp"
#include "planning/obstacle_distance_grid.hpp"
#include "sim/maze.hpp"
#include "test_grids.hpp"

using namespace botlab;
using namespace botlab::planning;
using botlab::planning::test_grids::grid_from_rows;

namespace {

constexpr int64_t kSecond = 1'000'000;

ExplorationInput input_at(int64_t t, const OccupancyGrid* map = nullptr, std::optional<Pose2D> pose = std::nullopt) {
  ExplorationInput in;
  in.now_us = t;
  in.map = map;
  in.pose = pose;
  return in;
}

bool has_status(const ExplorationOutput& out, ExplorationState s, ExplorationStatusCode c) {
  for (const auto& u : out.statuses) {
    if (u.state == s && u.status == c) return true;
  }
  return false;
}

// A 5 m x 4 m world at 0.05 m: outer walls, three rooms joined by 0.6 m doorways, a pillar.
OccupancyGrid make_world() {
  OccupancyGrid w(100, 80, 0.05, 0.0, 0.0, -100);
  const auto wall = [&](int x0, int y0, int x1, int y1) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) w(x, y) = 100;
  };
  wall(0, 0, 99, 1);
  wall(0, 78, 99, 79);
  wall(0, 0, 1, 79);
  wall(98, 0, 99, 79);
  wall(40, 0, 41, 50);   // wall between room A and B, doorway y 51..62
  wall(40, 63, 41, 79);
  wall(42, 40, 70, 41);  // B split into B (south) and C (north), doorway x 71..82
  wall(83, 40, 97, 41);
  wall(18, 18, 23, 23);  // pillar in room A
  return w;
}

// Reveals the map by ray casting from the robot in the world (free along each ray, the hit cell occupied).
void reveal(const OccupancyGrid& world, OccupancyGrid& map, const Pose2D& robot, double max_range = 3.0,
            int rays = 180) {
  for (int i = 0; i < rays; ++i) {
    const double a = 2.0 * M_PI * i / rays;
    const RayHit hit = cast_ray(world, robot.x, robot.y, a, max_range);
    const double step = 0.25 * world.meters_per_cell();
    for (double t = 0.0; t < hit.range - 1e-6; t += step) {
      const Cell c = map.world_to_cell(robot.x + t * std::cos(a), robot.y + t * std::sin(a));
      if (map.in_bounds(c) && map(c.x, c.y) <= 0) map(c.x, c.y) = -100;
    }
    if (hit.hit && map.in_bounds(hit.cell)) map(hit.cell.x, hit.cell.y) = 100;
  }
}

// Follows a path kinematically at `speed`.
struct KinematicRobot {
  Pose2D pose;
  std::deque<Pose2D> waypoints;
  void follow(const std::vector<Pose2D>& path) {
    waypoints.assign(path.begin() + 1, path.end());  // path[0] is where the robot is
  }
  void step(double dt, double speed) {
    double budget = speed * dt;
    while (budget > 0 && !waypoints.empty()) {
      const Pose2D& w = waypoints.front();
      const double d = distance(pose, w);
      if (d <= budget) {
        pose = {w.x, w.y, w.theta};
        budget -= d;
        waypoints.pop_front();
      } else {
        pose.theta = std::atan2(w.y - pose.y, w.x - pose.x);
        pose.x += budget * std::cos(pose.theta);
        pose.y += budget * std::sin(pose.theta);
        budget = 0;
      }
    }
  }
};

}  // namespace

TEST(ExplorationStateMachine, StaysInitializingUntilMapAndPose) {
  ExplorationStateMachine m;
  ExplorationOutput out = m.update(input_at(0));
  EXPECT_EQ(m.state(), ExplorationState::kInitializing);
  EXPECT_TRUE(has_status(out, ExplorationState::kInitializing, ExplorationStatusCode::kInProgress));
  out = m.update(input_at(kSecond, nullptr, Pose2D{0.5, 0.5, 0}));
  EXPECT_EQ(m.state(), ExplorationState::kInitializing);
  // A map with nothing known yet (published before the first scan) does not start exploring.
  const OccupancyGrid unknown(20, 20, 0.05, 0.0, 0.0, 0);
  out = m.update(input_at(2 * kSecond, &unknown, Pose2D{0.5, 0.5, 0}));
  EXPECT_EQ(m.state(), ExplorationState::kInitializing);
  OccupancyGrid first_scan = unknown;
  for (int y = 6; y < 14; ++y)
    for (int x = 6; x < 14; ++x) first_scan(x, y) = -100;
  out = m.update(input_at(3 * kSecond, &first_scan, std::nullopt));
  EXPECT_EQ(m.state(), ExplorationState::kExploringMap);
  EXPECT_TRUE(has_status(out, ExplorationState::kInitializing, ExplorationStatusCode::kComplete));
  // NaN poses are dropped, not taken as home.
  ExplorationStateMachine m2;
  const OccupancyGrid g = grid_from_rows({"#####", "#...#", "#...#", "#...#", "#####"}, 0.1);
  m2.update(input_at(0, &g, Pose2D{std::nan(""), 0.25, 0}));
  EXPECT_EQ(m2.state(), ExplorationState::kInitializing);
  EXPECT_EQ(m2.dropped_poses(), 1);
}

TEST(ExplorationStateMachine, KnownMapAtHomeCompletesOnceStillWithEveryStatus) {
  const OccupancyGrid g = grid_from_rows({"#######", "#.....#", "#.....#", "#.....#", "#.....#", "#.....#", "#######"}, 0.1);
  ExplorationStateMachine m;
  ExplorationOutput out = m.update(input_at(0, &g, Pose2D{0.35, 0.35, 0}));
  EXPECT_EQ(m.state(), ExplorationState::kReturningHome) << "at home, but not yet still for home_dwell_s";
  const ExplorationOutput later = m.update(input_at(kSecond, nullptr, Pose2D{0.352, 0.35, 0.01}));
  EXPECT_EQ(m.state(), ExplorationState::kCompleted);
  out.statuses.insert(out.statuses.end(), later.statuses.begin(), later.statuses.end());
  EXPECT_TRUE(has_status(out, ExplorationState::kInitializing, ExplorationStatusCode::kComplete));
  EXPECT_TRUE(has_status(out, ExplorationState::kExploringMap, ExplorationStatusCode::kComplete));
  EXPECT_TRUE(has_status(out, ExplorationState::kReturningHome, ExplorationStatusCode::kComplete));
  EXPECT_TRUE(has_status(out, ExplorationState::kCompleted, ExplorationStatusCode::kComplete));
}

TEST(ExplorationStateMachine, CompletesOnlyWhenStoppedAtHome) {
  const OccupancyGrid g = grid_from_rows({"#########", "#.......#", "#.......#", "#.......#", "#.......#", "#.......#",
                                          "#.......#", "#.......#", "#########"},
                                         0.1);
  ExplorationParams params;
  params.home_dwell_s = 1.0;
  ExplorationStateMachine m(params);
  const Pose2D home{0.45, 0.45, 0.0};
  m.update(input_at(0, &g, home));
  ASSERT_EQ(m.state(), ExplorationState::kReturningHome);
  // Still moving through home (2 cm per 0.1 s, inside the 5 cm tolerance): not completed.
  int64_t t = 0;
  for (int i = 0; i < 30; ++i) {
    t += kSecond / 10;
    const double dx = 0.02 * ((i % 4) - 1.5);
    m.update(input_at(t, nullptr, Pose2D{home.x + dx, home.y, 0.0}));
    ASSERT_EQ(m.state(), ExplorationState::kReturningHome) << "t " << t;
  }
  // Turning in place at home: not still either.
  for (int i = 0; i < 20; ++i) {
    t += kSecond / 10;
    m.update(input_at(t, nullptr, Pose2D{home.x, home.y, 0.1 * i}));
    ASSERT_EQ(m.state(), ExplorationState::kReturningHome);
  }
  // Stopped 3 cm from home (pose jitter of a few millimetres): completed after the dwell, not before.
  const int64_t stopped = t + kSecond / 10;
  bool completed = false;
  for (int i = 1; i <= 15 && !completed; ++i) {
    t += kSecond / 10;
    m.update(input_at(t, nullptr, Pose2D{home.x + 0.03 + 0.002 * (i % 2), home.y, 1.9}));
    completed = m.state() == ExplorationState::kCompleted;
    if (completed) {
      EXPECT_GE(t - stopped, kSecond);
    }
  }
  EXPECT_TRUE(completed);
  // Still, but outside the tolerance: not completed.
  ExplorationStateMachine far(params);
  far.update(input_at(0, &g, home));
  for (int64_t u = kSecond / 10; u < 3 * kSecond; u += kSecond / 10) {
    far.update(input_at(u, nullptr, Pose2D{home.x + 0.08, home.y, 0.0}));
  }
  EXPECT_EQ(far.state(), ExplorationState::kReturningHome);
}

// After relocalization the robot is driven home without exploring (the maze explorer's end).
TEST(ExplorationStateMachine, ReturnHomeOnlyPlansHomeFromWhereTheRobotIsWithoutExploring) {
  const OccupancyGrid world = make_world();
  ExplorationStateMachine m;
  const Pose2D home{0.5, 0.5, 0.0};
  m.return_home_to(home);
  const Pose2D robot{4.0, 3.0, 1.0};  // in room C, frontiers all around (the map is the world)
  const ExplorationOutput out = m.update(input_at(0, &world, robot));
  EXPECT_EQ(m.state(), ExplorationState::kReturningHome);
  EXPECT_FALSE(has_status(out, ExplorationState::kExploringMap, ExplorationStatusCode::kComplete));
  ASSERT_TRUE(out.path);
  EXPECT_LT(distance(out.path->poses.front(), robot), 1e-9);
  EXPECT_LT(distance(out.path->poses.back(), home), 0.06);
  EXPECT_EQ(m.home()->x, home.x);
  // Stopped at home: COMPLETED.
  m.update(input_at(kSecond, nullptr, Pose2D{0.51, 0.5, 0.0}));
  m.update(input_at(3 * kSecond, nullptr, Pose2D{0.51, 0.5, 0.0}));
  EXPECT_EQ(m.state(), ExplorationState::kCompleted);
  EXPECT_EQ(m.targets_visited(), 0);
}

TEST(ExplorationStateMachine, FailsWithAReasonWhenNoFrontierIsReachable) {
  // The only unknown space lies past a corridor too narrow for the robot.
  std::vector<std::string> rows(21, std::string(60, '#'));
  for (int r = 1; r < 20; ++r)
    for (int x = 1; x < 20; ++x) rows[static_cast<size_t>(r)][static_cast<size_t>(x)] = '.';
  for (int x = 20; x < 59; ++x) rows[10][static_cast<size_t>(x)] = '.';
  for (int r = 8; r <= 12; ++r) {  // a small unreachable room at its end, open to unknown space
    for (int x = 50; x < 59; ++x) rows[static_cast<size_t>(r)][static_cast<size_t>(x)] = '.';
    rows[static_cast<size_t>(r)][59] = '?';
  }
  const OccupancyGrid g = grid_from_rows(rows);
  ExplorationStateMachine m;
  const ExplorationOutput out = m.update(input_at(0, &g, Pose2D{0.5, 0.5, 0}));
  EXPECT_EQ(m.state(), ExplorationState::kFailed);
  EXPECT_NE(m.failure_reason().find("none is reachable"), std::string::npos) << m.failure_reason();
  EXPECT_TRUE(has_status(out, ExplorationState::kFailed, ExplorationStatusCode::kFailed));
}

TEST(ExplorationStateMachine, ResendsUntilConfirmedAndReplansWhenTheMapBlocksThePath) {
  // A room whose east end is unknown; the frontier target lies at the far end.
  std::vector<std::string> rows(24, std::string(80, '.'));
  rows.front() = rows.back() = std::string(80, '#');
  for (auto& r : rows) {
    r[0] = '#';
    for (int x = 70; x < 80; ++x) r[static_cast<size_t>(x)] = '?';
  }
  OccupancyGrid g = grid_from_rows(rows);
  ExplorationParams params;
  params.resend_period_s = 0.5;
  ExplorationStateMachine m(params);
  const Pose2D start{0.5, 0.575, 0};
  ExplorationOutput out = m.update(input_at(0, &g, start));
  ASSERT_EQ(m.state(), ExplorationState::kExploringMap);
  ASSERT_TRUE(out.path.has_value());
  const int64_t first = out.path->utime;
  EXPECT_EQ(out.path->poses.front().x, start.x);
  // Not confirmed: re-sent every 0.5 s with the same creation time.
  out = m.update(input_at(kSecond / 4, nullptr, start));
  EXPECT_FALSE(out.path.has_value());
  out = m.update(input_at(kSecond / 2, nullptr, start));
  ASSERT_TRUE(out.path.has_value());
  EXPECT_EQ(out.path->utime, first);
  ExplorationInput confirm = input_at(kSecond * 6 / 10, nullptr, start);
  confirm.confirmations = {first - 1, first};
  m.update(confirm);
  EXPECT_TRUE(m.path_confirmed());
  out = m.update(input_at(2 * kSecond, nullptr, start));
  EXPECT_FALSE(out.path.has_value());
  // A wall appears across the straight path, leaving a gap at the top: re-planned around it.
  for (int y = 1; y < 17; ++y) g(35, y) = 100;
  out = m.update(input_at(3 * kSecond, &g, start));
  ASSERT_TRUE(out.path.has_value());
  EXPECT_GT(out.path->utime, first);
  EXPECT_GT(out.path->poses.size(), 2u);
  EXPECT_FALSE(m.path_confirmed());
}

namespace {

// A seeded perfect maze of nx x ny tiles of 0.8 m (sim::Maze without extra openings or posts),
// rasterised at 0.05 m: walls +127, free -127. Tile (0, 0) is centred on the origin.
OccupancyGrid make_maze(unsigned seed, int nx, int ny) {
  sim::MazeParams p;
  p.columns = nx;
  p.rows = ny;
  p.tile_size = 0.8;
  p.extra_openings = 0;
  p.obstacles = 0;
  p.seed = seed;
  return sim::Maze::generate(p).world().ground_truth(0.05);
}

struct LoopResult {
  ExplorationState state;
  std::string failure;
  std::vector<ExplorationState> states, completed;
  double home_error = 0, min_clearance = 0, share = 0;
  int paths = 0, resends = 0, targets = 0;
  double seconds = 0;
};

LoopResult run_closed_loop(const OccupancyGrid& world, const Pose2D& start, const std::string& picture);

}  // namespace

TEST(ExplorationClosedLoop, KinematicRobotExploresTheWorldAndReturnsHome) {
  const LoopResult r = run_closed_loop(make_world(), {0.6, 0.6, 0.0}, "exploration_kinematic.png");
  ASSERT_EQ(r.state, ExplorationState::kCompleted) << r.failure;
  const std::vector<ExplorationState> expected = {ExplorationState::kInitializing, ExplorationState::kExploringMap,
                                                  ExplorationState::kReturningHome, ExplorationState::kCompleted};
  EXPECT_EQ(r.states, expected);
  EXPECT_EQ(r.completed, expected);
  EXPECT_LE(r.home_error, 0.05);
  EXPECT_GT(r.min_clearance, 0.1);
  EXPECT_GE(r.resends, r.paths);
  EXPECT_GE(r.targets, 3);
  EXPECT_GE(r.share, 0.95);
}

class ExplorationMaze : public ::testing::TestWithParam<unsigned> {};

TEST_P(ExplorationMaze, KinematicRobotExploresASeededMazeAndReturnsHome) {
  const LoopResult r = run_closed_loop(make_maze(GetParam(), 5, 4), {0.0, 0.0, 0.0},
                                       "exploration_maze_" + std::to_string(GetParam()) + ".png");
  ASSERT_EQ(r.state, ExplorationState::kCompleted) << r.failure;
  EXPECT_LE(r.home_error, 0.05);
  EXPECT_GT(r.min_clearance, 0.1);
  EXPECT_GE(r.share, 0.95);
}

INSTANTIATE_TEST_SUITE_P(Seeds, ExplorationMaze, ::testing::Values(1u, 2u, 3u));

namespace {

LoopResult run_closed_loop(const OccupancyGrid& world, const Pose2D& start, const std::string& picture) {
  OccupancyGrid map(world.width(), world.height(), world.meters_per_cell(), world.origin_x(), world.origin_y(), 0);
  ExplorationParams params;
  params.scan_time_s = 1.0;
  ExplorationStateMachine machine(params);
  KinematicRobot robot{start, {}};
  const Pose2D home = robot.pose;
  const ObstacleDistanceGrid world_clearance(world, false);
  const double dt = 0.1, speed = 0.4;
  std::vector<ExplorationState> states = {machine.state()};
  std::vector<ExplorationState> completed;
  int64_t last_path = -1;
  int paths = 0, resends = 0;
  double min_clearance = 1e9;
  std::vector<Point2> trace;
  std::vector<int64_t> confirmations;
  int64_t t = 0;
  for (int step = 0; step < 40000 && !machine.finished(); ++step, t += static_cast<int64_t>(dt * kSecond)) {
    reveal(world, map, robot.pose);
    const bool publish_map = step % 10 == 0;  // SLAM_MAP at 1 Hz
    ExplorationInput in = input_at(t, publish_map ? &map : nullptr, robot.pose);
    in.confirmations = confirmations;
    confirmations.clear();
    const ExplorationOutput out = machine.update(in);
    for (const auto& s : out.statuses) {
      if (s.state != states.back()) states.push_back(s.state);
      if (s.status == ExplorationStatusCode::kComplete &&
          (completed.empty() || completed.back() != s.state)) completed.push_back(s.state);
    }
    if (out.path) {
      EXPECT_NEAR(out.path->poses.front().x, robot.pose.x, 1e-9);
      if (out.path->utime != last_path) {
        // The controller misses the first copy of every path; it takes the re-sent one.
        last_path = out.path->utime;
        ++paths;
      } else {
        ++resends;
        robot.follow(out.path->poses);
        confirmations.push_back(out.path->utime);
      }
    }
    robot.step(dt, speed);
    trace.push_back({robot.pose.x, robot.pose.y});
    const Cell c = world.world_to_cell(robot.pose.x, robot.pose.y);
    min_clearance = std::min(min_clearance, world_clearance.distance(c.x, c.y));
  }
  // Explored share of the free space reachable from home.
  std::vector<uint8_t> seen(static_cast<size_t>(world.num_cells()), 0);
  std::deque<Cell> queue{world.world_to_cell(home.x, home.y)};
  seen[world.index(queue.front().x, queue.front().y)] = 1;
  int reachable = 0, explored = 0;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    ++reachable;
    explored += map(c.x, c.y) != 0 ? 1 : 0;
    const int d[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& o : d) {
      const Cell n{c.x + o[0], c.y + o[1]};
      if (world.in_bounds(n) && world(n.x, n.y) < 0 && !seen[world.index(n.x, n.y)]) {
        seen[world.index(n.x, n.y)] = 1;
        queue.push_back(n);
      }
    }
  }
  LoopResult r;
  r.state = machine.state();
  r.failure = machine.failure_reason();
  r.states = states;
  r.completed = completed;
  r.home_error = distance(robot.pose, home);
  r.min_clearance = min_clearance;
  r.share = static_cast<double>(explored) / reachable;
  r.paths = paths;
  r.resends = resends;
  r.targets = machine.targets_visited();
  r.seconds = utime_to_seconds(t);
  std::printf("explored %.1f %% of %d reachable free cells, %d targets, %d paths, home error %.3f m, %.0f s\n",
              100.0 * r.share, reachable, r.targets, paths, r.home_error, r.seconds);
  // A picture of the final map and the robot's trace, for the report.
  const std::string dir = std::string(BOTLAB_BIN_DIR) + "/../out/planning";
  std::filesystem::create_directories(dir);
  viz::GridImage image(map, 4);
  image.draw_path(trace, viz::kBlue, 1);
  image.draw_pose(home, viz::kGreen);
  image.save(dir + "/" + picture);
  return r;
}

}  // namespace

TEST(ExplorationStateMachine, AStalledRobotGivesUpTheTarget) {
  std::vector<std::string> rows(24, std::string(80, '.'));
  rows.front() = rows.back() = std::string(80, '#');
  for (auto& r : rows) {
    r[0] = '#';
    for (int x = 70; x < 80; ++x) r[static_cast<size_t>(x)] = '?';
  }
  const OccupancyGrid g = grid_from_rows(rows);
  ExplorationParams params;
  params.stall_time_s = 5.0;
  ExplorationStateMachine m(params);
  const Pose2D start{0.5, 0.575, 0};
  ExplorationOutput out = m.update(input_at(0, &g, start));
  ASSERT_TRUE(out.path.has_value());
  ExplorationInput confirm = input_at(kSecond / 10, nullptr, start);
  confirm.confirmations = {out.path->utime};
  m.update(confirm);
  // The robot never moves: before the stall time nothing happens, after it the target is given
  // up, the frontier counts as exhausted and the robot (still at home) completes.
  m.update(input_at(4 * kSecond, nullptr, start));
  EXPECT_EQ(m.state(), ExplorationState::kExploringMap);
  bool gave_up = false;
  for (int64_t t = 5 * kSecond; t < 7 * kSecond; t += kSecond / 10) {
    out = m.update(input_at(t, nullptr, start));
    for (const auto& line : out.log) gave_up |= line.find("gave up") != std::string::npos;
  }
  EXPECT_TRUE(gave_up);
  EXPECT_EQ(m.state(), ExplorationState::kCompleted);
}
