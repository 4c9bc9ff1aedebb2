#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "common/random.hpp"
#include "planning/astar.hpp"
#include "planning/frontiers.hpp"
#include "test_grids.hpp"

using namespace botlab;
using namespace botlab::planning;
using botlab::planning::test_grids::grid_from_rows;

namespace {
AStarPlanner planner_for(const OccupancyGrid& g) {
  AStarPlanner p;
  p.set_map(g);
  return p;
}
}  // namespace

TEST(Frontiers, TwoClustersWithCentroidsAndReachableTargets) {
  // Free room with unknown space on the left and right; a separate free pocket (behind a wall)
  // next to unknown space must not produce a frontier: BFS from the robot never reaches it.
  const OccupancyGrid g = grid_from_rows({
      "##############################",
      "?............................?",
      "?............................?",
      "?............................?",
      "?............................?",
      "?............................?",
      "?............................?",
      "##############################",
      "#....?????????????????????????",
      "##############################",
  }, 0.05);
  AStarPlanner planner = planner_for(g);
  const Pose2D robot = {0.75, 0.3, 0};  // inside the room
  const std::vector<Frontier> fs = find_frontiers(g, planner, robot);
  ASSERT_EQ(fs.size(), 2u);
  for (const Frontier& f : fs) {
    EXPECT_EQ(f.cells.size(), 6u);
    const bool left = f.centroid.x < 0.75;
    EXPECT_NEAR(f.centroid.x, left ? 0.025 : 1.475, 1e-9);
    EXPECT_NEAR(f.centroid.y, 0.3, 1e-9);  // rows y = 3..8 -> centres 0.175..0.425
    ASSERT_TRUE(f.target_cell.has_value());
    EXPECT_TRUE(planner.is_valid_cell(f.target_cell->x, f.target_cell->y));
    // The nearest valid cell to the centroid: the unknown column and the outside are obstacles,
    // so the target is the first column with more than 0.1 m clearance.
    EXPECT_NEAR(f.target.x, left ? 0.175 : 1.325, 1e-9);
    EXPECT_NEAR(f.target_to_frontier, 0.15, 1e-9);
  }
}

TEST(Frontiers, SmallClustersAreIgnoredAndAKnownMapHasNone) {
  const OccupancyGrid g = grid_from_rows({
      "##########",
      "#........#",
      "#........?",
      "#........#",
      "##########",
  });
  AStarPlanner planner = planner_for(g);
  EXPECT_EQ(find_frontiers(g, planner, {0.2, 0.1, 0}).size(), 1u);
  EXPECT_EQ(find_frontiers(g, planner, {0.2, 0.1, 0}, FrontierParams{2}).size(), 0u);
  const OccupancyGrid closed = grid_from_rows({"#####", "#...#", "#####"});
  AStarPlanner p2 = planner_for(closed);
  EXPECT_TRUE(find_frontiers(closed, p2, {0.1, 0.075, 0}).empty());
}

TEST(Frontiers, UnreachableFrontierHasNoTargetNearby) {
  // The unknown area is only next to a 1-cell free corridor the robot cannot fit through:
  // the nearest reachable cell is far from the frontier.
  std::vector<std::string> rows(21, std::string(60, '#'));
  for (int r = 1; r < 20; ++r) {
    for (int x = 1; x < 20; ++x) rows[static_cast<size_t>(r)][static_cast<size_t>(x)] = '.';
  }
  for (int x = 20; x < 59; ++x) rows[10][static_cast<size_t>(x)] = '.';  // a narrow corridor
  rows[10][59] = '?';
  const OccupancyGrid g = grid_from_rows(rows);
  AStarPlanner planner = planner_for(g);
  const std::vector<Frontier> fs = find_frontiers(g, planner, {0.5, 0.5, 0});
  ASSERT_EQ(fs.size(), 1u);
  ASSERT_TRUE(fs[0].target_cell.has_value());
  EXPECT_GT(fs[0].target_to_frontier, 1.5);
}

TEST(Frontiers, BadRobotPoseGivesNoFrontiers) {
  const OccupancyGrid g = grid_from_rows({"?????", "?...?", "?????"});
  AStarPlanner planner = planner_for(g);
  EXPECT_TRUE(find_frontiers(g, planner, {std::nan(""), 0, 0}).empty());
  EXPECT_TRUE(find_frontiers(g, planner, {50.0, 50.0, 0}).empty());
  EXPECT_TRUE(find_frontiers(OccupancyGrid{}, planner, {0, 0, 0}).empty());
  EXPECT_FALSE(find_frontiers(g, planner, {0.1, 0.075, 0}).empty());
}

// The frontier search as first written (one scan of every reachable cell per cluster), kept here
// as the reference: the linear-time search must give exactly the same clusters, in the same
// order, with the same targets.
namespace reference {
std::optional<Cell> nearest_matching(const OccupancyGrid& map, Cell c, int radius, auto&& pred) {
  std::optional<Cell> best;
  int best_d2 = std::numeric_limits<int>::max();
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const Cell n{c.x + dx, c.y + dy};
      const int d2 = dx * dx + dy * dy;
      if (d2 < best_d2 && d2 <= radius * radius && map.in_bounds(n) && pred(n)) {
        best = n;
        best_d2 = d2;
      }
    }
  }
  return best;
}

std::vector<Frontier> reference_find_frontiers(const OccupancyGrid& map, const AStarPlanner& planner, const Pose2D& robot,
                                     const FrontierParams& params = {}) {
  std::vector<Frontier> out;
  if (map.empty() || !std::isfinite(robot.x) || !std::isfinite(robot.y)) {
    return out;
  }
  const int w = map.width(), h = map.height();
  const auto& cells = map.cells();
  const auto is_free = [&](Cell c) { return cells[map.index(c.x, c.y)] < 0; };
  const int search_radius = std::max(1, static_cast<int>(std::ceil(0.3 / map.meters_per_cell())));
  const std::optional<Cell> seed = nearest_matching(map, map.world_to_cell(robot.x, robot.y), search_radius, is_free);
  if (!seed) {
    return out;
  }
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  // 1: reached free cell, 2: frontier cell, 3: frontier cell already clustered.
  std::vector<uint8_t> mark(n, 0);
  std::deque<Cell> queue;
  mark[map.index(seed->x, seed->y)] = 1;
  queue.push_back(*seed);
  const int d4[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  const int d8[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  std::vector<Cell> frontier_cells;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (const auto& d : d4) {
      const Cell nb{c.x + d[0], c.y + d[1]};
      if (!map.in_bounds(nb)) {
        continue;
      }
      uint8_t& m = mark[map.index(nb.x, nb.y)];
      if (m != 0) {
        continue;
      }
      const int8_t v = cells[map.index(nb.x, nb.y)];
      if (v < 0) {
        m = 1;
        queue.push_back(nb);
      } else if (v == 0) {
        m = 2;
        frontier_cells.push_back(nb);
      }
    }
  }
  // Cells the planner can reach from the robot: flood over valid cells without corner cutting.
  std::vector<uint8_t> reach(n, 0);
  std::vector<Cell> reachable;
  const Cell robot_cell = map.world_to_cell(robot.x, robot.y);
  const std::optional<Cell> start =
      nearest_matching(map, robot_cell, search_radius, [&](Cell c) { return planner.is_valid_cell(c.x, c.y); });
  if (start) {
    reach[map.index(start->x, start->y)] = 1;
    queue.push_back(*start);
    reachable.push_back(*start);
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      for (const auto& d : d8) {
        const Cell nb{c.x + d[0], c.y + d[1]};
        if (!planner.is_valid_cell(nb.x, nb.y) || reach[map.index(nb.x, nb.y)]) {
          continue;
        }
        if (d[0] != 0 && d[1] != 0 &&
            (!planner.is_valid_cell(c.x + d[0], c.y) || !planner.is_valid_cell(c.x, c.y + d[1]))) {
          continue;
        }
        reach[map.index(nb.x, nb.y)] = 1;
        queue.push_back(nb);
        reachable.push_back(nb);
      }
    }
  }
  // Cluster the frontier cells (8-connected).
  for (const Cell& f0 : frontier_cells) {
    if (mark[map.index(f0.x, f0.y)] != 2) {
      continue;
    }
    Frontier fr;
    mark[map.index(f0.x, f0.y)] = 3;
    queue.push_back(f0);
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      fr.cells.push_back(c);
      for (const auto& d : d8) {
        const Cell nb{c.x + d[0], c.y + d[1]};
        if (map.in_bounds(nb) && mark[map.index(nb.x, nb.y)] == 2) {
          mark[map.index(nb.x, nb.y)] = 3;
          queue.push_back(nb);
        }
      }
    }
    if (static_cast<int>(fr.cells.size()) < params.min_cells) {
      continue;
    }
    double sx = 0.0, sy = 0.0;
    for (const Cell& c : fr.cells) {
      const Point2 p = map.cell_center(c.x, c.y);
      sx += p.x;
      sy += p.y;
    }
    fr.centroid = {sx / static_cast<double>(fr.cells.size()), sy / static_cast<double>(fr.cells.size())};
    double best = std::numeric_limits<double>::infinity();
    for (const Cell& c : reachable) {
      const Point2 p = map.cell_center(c.x, c.y);
      const double d2 = (p.x - fr.centroid.x) * (p.x - fr.centroid.x) + (p.y - fr.centroid.y) * (p.y - fr.centroid.y);
      if (d2 < best) {
        best = d2;
        fr.target_cell = c;
        fr.target = p;
      }
    }
    if (fr.target_cell) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Cell& c : fr.cells) {
        const Point2 p = map.cell_center(c.x, c.y);
        nearest = std::min(nearest, std::hypot(p.x - fr.target.x, p.y - fr.target.y));
      }
      fr.target_to_frontier = nearest;
    }
    out.push_back(std::move(fr));
  }
  return out;
}

}  // namespace reference

namespace {
void expect_same_frontiers(const OccupancyGrid& g, const Pose2D& robot) {
  AStarPlanner planner;
  planner.set_map(g);
  const std::vector<Frontier> fast = find_frontiers(g, planner, robot);
  const std::vector<Frontier> ref = reference::reference_find_frontiers(g, planner, robot);
  ASSERT_EQ(fast.size(), ref.size());
  for (size_t i = 0; i < fast.size(); ++i) {
    ASSERT_EQ(fast[i].cells.size(), ref[i].cells.size()) << "cluster " << i;
    for (size_t k = 0; k < fast[i].cells.size(); ++k) {
      EXPECT_EQ(fast[i].cells[k].x, ref[i].cells[k].x);
      EXPECT_EQ(fast[i].cells[k].y, ref[i].cells[k].y);
    }
    EXPECT_EQ(fast[i].centroid.x, ref[i].centroid.x);
    EXPECT_EQ(fast[i].centroid.y, ref[i].centroid.y);
    ASSERT_EQ(fast[i].target_cell.has_value(), ref[i].target_cell.has_value()) << "cluster " << i;
    if (ref[i].target_cell) {
      EXPECT_EQ(fast[i].target_cell->x, ref[i].target_cell->x) << "cluster " << i;
      EXPECT_EQ(fast[i].target_cell->y, ref[i].target_cell->y) << "cluster " << i;
      EXPECT_EQ(fast[i].target.x, ref[i].target.x);
      EXPECT_EQ(fast[i].target.y, ref[i].target.y);
      EXPECT_EQ(fast[i].target_to_frontier, ref[i].target_to_frontier);
    }
  }
}
}  // namespace

TEST(Frontiers, LinearSearchEqualsTheReferenceOnRandomGrids) {
  Rng rng(20261220);
  const auto u = [](Rng& r) { return r.uniform(); };
  int with_targets = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int w = 20 + static_cast<int>(u(rng) * 60), h = 20 + static_cast<int>(u(rng) * 60);
    const double p_occ = 0.02 + 0.15 * u(rng), p_unk = 0.02 + 0.2 * u(rng);
    OccupancyGrid g = botlab::planning::test_grids::random_grid(rng, w, h, p_occ, p_unk, 0.05);
    // A free blob around the robot so that the floods have room to run.
    const int bx = w / 2, by = h / 2, br = 4 + trial % 6;
    for (int y = by - br; y <= by + br; ++y)
      for (int x = bx - br; x <= bx + br; ++x)
        if (g.in_bounds(x, y)) g(x, y) = -100;
    const Point2 c = g.cell_center(bx, by);
    ASSERT_NO_FATAL_FAILURE(expect_same_frontiers(g, Pose2D{c.x, c.y, 0.0})) << "trial " << trial;
    AStarPlanner p;
    p.set_map(g);
    for (const Frontier& f : find_frontiers(g, p, Pose2D{c.x, c.y, 0.0})) with_targets += f.target_cell ? 1 : 0;
  }
  EXPECT_GT(with_targets, 100);  // the comparison covered many targets, not only empty results
}

TEST(Frontiers, LinearSearchEqualsTheReferenceOnAWalledRoomWithManyClusters) {
  // A walled room with a one-cell unknown gap every third wall cell: one cluster per gap, in a
  // symmetric room (targets equidistant from several reachable cells).
  const int n = 61;
  OccupancyGrid g(n + 2, n + 2, 0.05, 0.0, 0.0, 0);
  for (int y = 1; y <= n; ++y)
    for (int x = 1; x <= n; ++x) g(x, y) = -100;
  for (int i = 0; i < n + 2; ++i) {
    const int8_t v = i % 3 == 1 ? 0 : 100;
    g(i, 0) = v;
    g(i, n + 1) = v;
    g(0, i) = v;
    g(n + 1, i) = v;
  }
  const Point2 c = g.cell_center(n / 2 + 1, n / 2 + 1);
  expect_same_frontiers(g, Pose2D{c.x, c.y, 0.0});
  AStarPlanner p;
  p.set_map(g);
  EXPECT_GT(find_frontiers(g, p, Pose2D{c.x, c.y, 0.0}).size(), 60u);
}
