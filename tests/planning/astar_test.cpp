#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>

#include "common/random.hpp"
#include "planning/astar.hpp"
#include "planning/astar_cases.hpp"
#include "planning/grid_search.hpp"
#include "test_grids.hpp"

using namespace botlab;
using namespace botlab::planning;
using botlab::planning::test_grids::grid_from_rows;
using botlab::planning::test_grids::random_grid;

namespace {

// Independent reference: Dijkstra with brute-force obstacle distances, the same cost model.
double dijkstra_cost(const OccupancyGrid& g, const SearchParams& p, Cell s, Cell t) {
  const int w = g.width(), h = g.height();
  std::vector<double> dist(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double best = std::min({x + 1.0, w - 1.0 * x, y + 1.0, h - 1.0 * y});  // the outside is unknown
      for (int oy = 0; oy < h; ++oy) {
        for (int ox = 0; ox < w; ++ox) {
          if (g(ox, oy) >= 0) {
            best = std::min(best, std::hypot(ox - x, oy - y));
          }
        }
      }
      dist[g.index(x, y)] = best * g.meters_per_cell();
    }
  }
  const auto valid = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && dist[g.index(x, y)] > p.min_distance_to_obstacle;
  };
  const auto extra = [&](int x, int y) {
    const double d = dist[g.index(x, y)];
    return d < p.max_distance_with_cost ? std::pow(p.max_distance_with_cost - d, p.distance_cost_exponent) : 0.0;
  };
  const double inf = std::numeric_limits<double>::infinity();
  if (!valid(s.x, s.y) || !valid(t.x, t.y)) {
    return inf;
  }
  std::vector<double> best(dist.size(), inf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  best[g.index(s.x, s.y)] = 0;
  open.push({0.0, static_cast<int>(g.index(s.x, s.y))});
  while (!open.empty()) {
    auto [c, i] = open.top();
    open.pop();
    if (c > best[static_cast<size_t>(i)]) {
      continue;
    }
    const int x = i % w, y = i / w;
    if (x == t.x && y == t.y) {
      return c;
    }
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !valid(x + dx, y + dy)) {
          continue;
        }
        if (dx != 0 && dy != 0 && (!valid(x + dx, y) || !valid(x, y + dy))) {
          continue;
        }
        const double nc = c + ((dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0) + extra(x + dx, y + dy);
        const size_t ni = g.index(x + dx, y + dy);
        if (nc < best[ni]) {
          best[ni] = nc;
          open.push({nc, static_cast<int>(ni)});
        }
      }
    }
  }
  return inf;
}

}  // namespace

TEST(AStar, OptimalAgainstDijkstraOnRandomGrids) {
  Rng rng(7);
  int compared = 0, both_found = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int w = 8 + static_cast<int>(rng.below(25)), h = 8 + static_cast<int>(rng.below(25));
    const OccupancyGrid g = random_grid(rng, w, h, 0.04 + (rng.below(10)) / 100.0, 0.01, 0.05);
    SearchParams p;
    p.min_distance_to_obstacle = trial % 3 == 0 ? 0.0 : 0.05;
    p.max_distance_with_cost = trial % 2 ? 0.3 : 0.0;
    p.distance_cost_exponent = trial % 4 == 1 ? 2.0 : 1.0;
    AStarPlanner planner(p);
    planner.set_map(g);
    for (int q = 0; q < 10; ++q) {
      const Cell s{static_cast<int>(rng.below(w)), static_cast<int>(rng.below(h))};
      const Cell t{static_cast<int>(rng.below(w)), static_cast<int>(rng.below(h))};
      const Point2 sp = g.cell_center(s.x, s.y), tp = g.cell_center(t.x, t.y);
      const PlanResult r = planner.plan({sp.x, sp.y, 0}, {tp.x, tp.y, 0});
      const double expected = dijkstra_cost(g, p, s, t);
      ++compared;
      if (std::isinf(expected)) {
        EXPECT_FALSE(r.ok()) << "trial " << trial;
        EXPECT_EQ(r.path.size(), 1u);
      } else {
        ASSERT_TRUE(r.ok()) << "trial " << trial << ": " << r.reason;
        EXPECT_NEAR(r.cost, expected, 1e-9 * std::max(1.0, expected)) << "trial " << trial;
        ++both_found;
      }
    }
  }
  EXPECT_GT(both_found, compared / 4);  // the comparison must not be vacuous
}

TEST(AStar, NoCornerCutting) {
  // The only way from A to B would be a diagonal squeeze between two obstacles touching at a corner.
  GridSearch search;
  // 3x3: . #    passable layout (y up): (0,0) free, (1,0) blocked, (0,1) blocked, (1,1) free
  //      # .
  std::vector<uint8_t> pass = {1, 0, 0, 1};
  search.set_grid(2, 2, pass);
  EXPECT_FALSE(search.search(0, 0, 1, 1, Heuristic::kOctile).found);
  pass = {1, 1, 0, 1};  // one side free: the diagonal still needs both
  search.set_grid(2, 2, pass);
  const GridSearchResult r = search.search(0, 0, 1, 1, Heuristic::kOctile);
  ASSERT_TRUE(r.found);
  EXPECT_DOUBLE_EQ(r.cost, 2.0);  // two cardinal moves, not sqrt(2)
  pass = {1, 1, 1, 1};
  search.set_grid(2, 2, pass);
  EXPECT_DOUBLE_EQ(search.search(0, 0, 1, 1, Heuristic::kOctile).cost, std::sqrt(2.0));
}

TEST(AStar, PruneCollinearKeepsOnlyTurns) {
  const std::vector<Cell> cells = {{0, 0}, {1, 0}, {2, 0}, {3, 1}, {4, 2}, {4, 3}, {4, 4}};
  const std::vector<Cell> pruned = prune_collinear(cells);
  const std::vector<Cell> expected = {{0, 0}, {2, 0}, {4, 2}, {4, 4}};
  EXPECT_EQ(pruned, expected);
  EXPECT_EQ(prune_collinear({{0, 0}, {1, 1}}).size(), 2u);
}

TEST(AStar, PathIsPrunedStartsAtStartEndsAtGoalAndKeepsClearance) {
  const OccupancyGrid g = grid_from_rows({
      "..............................",
      "..............................",
      "..............................",
      "..........#######.............",
      "..........#######.............",
      "..........#######.............",
      "..........#######.............",
      "..............................",
      "..............................",
      "..............................",
  });
  AStarPlanner planner;  // defaults: 0.1 m radius, 1.0 m cost distance
  SearchParams p = planner.params();
  p.unknown_is_obstacle = false;
  planner.set_params(p);
  planner.set_map(g);
  const Pose2D start{0.12, 0.26, 0.3}, goal{1.40, 0.27, -1.0};
  const PlanResult r = planner.plan(start, goal);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.path.front().x, start.x);
  EXPECT_EQ(r.path.front().theta, start.theta);
  EXPECT_EQ(r.path.back().x, goal.x);
  EXPECT_EQ(r.path.back().theta, goal.theta);
  EXPECT_LT(static_cast<int>(r.path.size()), r.num_cells);  // pruned
  for (size_t i = 1; i + 1 < r.path.size(); ++i) {        // only turns remain
    const double a = std::atan2(r.path[i].y - r.path[i - 1].y, r.path[i].x - r.path[i - 1].x);
    const double b = std::atan2(r.path[i + 1].y - r.path[i].y, r.path[i + 1].x - r.path[i].x);
    EXPECT_GT(std::abs(angle_diff(a, b)), 1e-6) << i;
  }
  std::string why;
  EXPECT_TRUE(path_is_safe(r.path, g, 0.1, &why)) << why;
  EXPECT_TRUE(planner.is_path_valid(r.path));
  // Without a safety cost the path hugs the obstacle (within 0.1-0.15 m); with it, it keeps farther away.
  double min_clear_with = 1e9;
  for (const Pose2D& q : r.path) {
    const Cell c = g.world_to_cell(q.x, q.y);
    min_clear_with = std::min(min_clear_with, planner.distances().distance(c.x, c.y));
  }
  EXPECT_GT(min_clear_with, 0.1);
}

TEST(AStar, PlansTheSameOnAMapThatGrewAndMovedItsOrigin) {
  // SLAM's map grows (mapping.grow): the next SLAM_MAP has more cells (unknown) and another
  // origin. The planner works in world coordinates: the same query gives the same path.
  OccupancyGrid g = grid_from_rows({
      "..............................",
      "..............................",
      "..............................",
      "..............................",
      "..............................",
      "..............................",
      "..............................",
      "..........#######.............",
      "..........#######.............",
      "..........#######.............",
      "..........#######.............",
      "..............................",
      "..............................",
      "..............................",
      "..............................",
      "..............................",
      "..............................",
      "..............................",
  }, 0.05, -0.4, -0.3);
  AStarPlanner planner;
  planner.set_map(g);
  const Pose2D start{-0.28, -0.08, 0.0}, goal{0.95, -0.12, 0.0};
  const PlanResult before = planner.plan(start, goal);
  ASSERT_TRUE(before.ok()) << before.reason;
  ASSERT_TRUE(g.grow_to_include(-1.3, -0.9, 2.1, 0.6, 4));  // new cells unknown
  ASSERT_NE(g.origin_x(), -0.4);
  planner.set_map(g);
  const PlanResult after = planner.plan(start, goal);
  ASSERT_TRUE(after.ok()) << after.reason;
  ASSERT_EQ(after.path.size(), before.path.size());
  for (size_t i = 0; i < after.path.size(); ++i) {
    EXPECT_NEAR(after.path[i].x, before.path[i].x, 1e-9) << i;
    EXPECT_NEAR(after.path[i].y, before.path[i].y, 1e-9) << i;
  }
}

TEST(AStar, SafetyCostPushesPathsAwayFromWalls) {
  // A 2 m wide corridor: the cheapest path runs down its middle, not along a wall.
  std::vector<std::string> rows(42, std::string(80, '.'));
  rows.front() = rows.back() = std::string(80, '#');
  const OccupancyGrid g = grid_from_rows(rows);
  SearchParams p;
  p.unknown_is_obstacle = false;
  AStarPlanner planner(p);
  planner.set_map(g);
  const PlanResult r = planner.plan({0.2, 0.3, 0}, {3.8, 0.3, 0});
  ASSERT_TRUE(r.ok());
  double max_y = 0;
  for (const Pose2D& q : r.path) {
    max_y = std::max(max_y, q.y);
  }
  EXPECT_GT(max_y, 0.8);  // went out towards the middle (y = 1.05)
  p.max_distance_with_cost = 0.0;
  planner.set_params(p);
  const PlanResult straight = planner.plan({0.2, 0.3, 0}, {3.8, 0.3, 0});
  ASSERT_TRUE(straight.ok());
  EXPECT_EQ(straight.path.size(), 2u);
}

TEST(AStar, ClearanceBoundaryIsStrict) {
  // A cell exactly min_distance_to_obstacle from an obstacle is invalid; one farther is valid.
  OccupancyGrid g(20, 20, 0.05, 0, 0, -100);
  g(10, 10) = 100;
  SearchParams p;
  p.unknown_is_obstacle = false;
  AStarPlanner planner(p);
  planner.set_map(g);
  EXPECT_FALSE(planner.is_valid_cell(12, 10));  // 0.10 m
  EXPECT_TRUE(planner.is_valid_cell(13, 10));   // 0.15 m
  EXPECT_TRUE(planner.is_valid_cell(12, 11));   // 0.112 m
  const Point2 too_close = g.cell_center(12, 10);
  const PlanResult r = planner.plan({0.1, 0.1, 0}, {too_close.x, too_close.y, 0});
  EXPECT_EQ(r.status, PlanStatus::kGoalInObstacle);
  const PlanResult r2 = planner.plan({too_close.x, too_close.y, 0}, {0.1, 0.1, 0});
  EXPECT_EQ(r2.status, PlanStatus::kStartInObstacle);
  EXPECT_EQ(r2.path.size(), 1u);
  EXPECT_EQ(r2.path[0].x, too_close.x);
}

TEST(AStarBadInput, FailuresReturnTheStartAndAReason) {
  const OccupancyGrid g = grid_from_rows({
      "..........",
      "....#.....",
      "..........",
      "..........",
      "..........",
  }, 0.1);
  SearchParams p;
  p.unknown_is_obstacle = false;
  AStarPlanner planner(p);
  // No map yet.
  PlanResult r = planner.plan({0.1, 0.1, 0}, {0.5, 0.2, 0});
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  planner.set_map(g);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    Pose2D start, goal;
    PlanStatus expected;
  };
  const std::vector<Case> cases = {
      {{nan, 0.2, 0}, {0.8, 0.2, 0}, PlanStatus::kInvalidInput},
      {{0.2, 0.2, 0}, {0.8, nan, 0}, PlanStatus::kInvalidInput},
      {{0.2, 0.2, inf}, {0.8, 0.2, 0}, PlanStatus::kInvalidInput},
      {{-0.5, 0.2, 0}, {0.8, 0.2, 0}, PlanStatus::kStartOutsideMap},
      {{0.2, 0.2, 0}, {1.8, 0.2, 0}, PlanStatus::kGoalOutsideMap},
      {{0.2, 0.2, 0}, {0.8, -1e30, 0}, PlanStatus::kGoalOutsideMap},
      {{0.45, 0.35, 0}, {0.8, 0.2, 0}, PlanStatus::kStartInObstacle},  // in the obstacle
      {{0.2, 0.2, 0}, {0.45, 0.35, 0}, PlanStatus::kGoalInObstacle},
      {{0.2, 0.2, 0}, {0.55, 0.35, 0}, PlanStatus::kGoalInObstacle},   // next to it
  };
  for (const Case& c : cases) {
    r = planner.plan(c.start, c.goal);
    EXPECT_EQ(r.status, c.expected) << r.reason;
    EXPECT_FALSE(r.reason.empty());
    ASSERT_EQ(r.path.size(), 1u);
    if (std::isfinite(c.start.x)) {
      EXPECT_EQ(r.path[0].x, c.start.x);
    }
  }
  r = planner.plan({0.2, 0.2, 0}, {0.8, 0.2, 0});
  EXPECT_TRUE(r.ok()) << r.reason;
}

TEST(AStarBadInput, FullyBlockedAndWalledOffMaps) {
  OccupancyGrid blocked(50, 50, 0.05, 0, 0, 100);
  AStarPlanner planner;
  planner.set_map(blocked);
  EXPECT_EQ(planner.plan({1, 1, 0}, {2, 2, 0}).status, PlanStatus::kStartInObstacle);
  OccupancyGrid unknown(50, 50, 0.05, 0, 0, 0);
  planner.set_map(unknown);
  EXPECT_EQ(planner.plan({1, 1, 0}, {2, 2, 0}).status, PlanStatus::kStartInObstacle);
  // Two free rooms with a wall between them: the search ends with "no path", not forever.
  OccupancyGrid rooms(60, 30, 0.05, 0, 0, -100);
  for (int y = 0; y < 30; ++y) {
    rooms(30, y) = 100;
  }
  planner.set_map(rooms);
  const PlanResult r = planner.plan({0.5, 0.7, 0}, {2.5, 0.7, 0});
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_GT(r.expansions, 0);
  EXPECT_EQ(r.path.size(), 1u);
}

TEST(AStar, PathValidityNoticesNewObstacles) {
  OccupancyGrid g(60, 20, 0.05, 0, 0, -100);
  SearchParams p;
  p.unknown_is_obstacle = false;
  AStarPlanner planner(p);
  planner.set_map(g);
  const PlanResult r = planner.plan({0.3, 0.5, 0}, {2.7, 0.5, 0});
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(planner.is_path_valid(r.path));
  g(30, 10) = 100;  // an obstacle appears on the straight path
  planner.set_map(g);
  EXPECT_FALSE(planner.is_path_valid(r.path));
  const PlanResult again = planner.plan({0.3, 0.5, 0}, {2.7, 0.5, 0});
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(planner.is_path_valid(again.path));
  EXPECT_GT(again.path.size(), 2u);
}

TEST(AStarCases, ParserRejectsMalformedFiles) {
  EXPECT_EQ(parse_astar_cases("2\n0 0 1 1 1\n0 0 2 2 0\n9 9 9 9 9\n").size(), 2u);
  EXPECT_THROW(parse_astar_cases(""), std::runtime_error);
  EXPECT_THROW(parse_astar_cases("x\n"), std::runtime_error);
  EXPECT_THROW(parse_astar_cases("2\n0 0 1 1 1\n"), std::runtime_error);
  EXPECT_THROW(parse_astar_cases("1\n0 0 1 1\n"), std::runtime_error);
  EXPECT_THROW(parse_astar_cases("1\n0 0 nan 1 1\n"), std::runtime_error);
  EXPECT_THROW(parse_astar_cases("1\n0 0 1 1 2\n"), std::runtime_error);
  EXPECT_THROW(parse_astar_cases("-1\n"), std::runtime_error);
}

TEST(AStarCases, StatisticsAreCorrect) {
  const TimingStats s = timing_stats({4, 1, 3, 2});
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_NEAR(s.stddev, std::sqrt(1.25), 1e-12);
  EXPECT_EQ(timing_stats({}).count, 0);
}

TEST(AStarCases, SafetyCheckRejectsPathsThroughObstacles) {
  OccupancyGrid g(40, 40, 0.05, 0, 0, -100);
  g(20, 20) = 100;
  EXPECT_FALSE(path_is_safe({{0.5, 1.025, 0}, {1.5, 1.025, 0}}, g, 0.1));   // passes through it
  EXPECT_FALSE(path_is_safe({{0.5, 1.125, 0}, {1.5, 1.125, 0}}, g, 0.1));   // 0.1 m away: too close
  EXPECT_TRUE(path_is_safe({{0.5, 1.175, 0}, {1.5, 1.175, 0}}, g, 0.1));    // 0.15 m away
}

TEST(AStar, StartTooCloseEscapesToClearanceWhenAllowed) {
  OccupancyGrid g(40, 40, 0.05, 0, 0, -100);
  for (int y = 0; y < 40; ++y) g(10, y) = 100;  // a wall at x = 0.5 m
  SearchParams p;
  p.unknown_is_obstacle = false;
  AStarPlanner planner(p);
  planner.set_map(g);
  const Pose2D start{0.57, 1.0, 0};  // 0.05 m from the wall: too close
  const Pose2D goal{1.5, 1.0, 0};
  EXPECT_EQ(planner.plan(start, goal).status, PlanStatus::kStartInObstacle);
  p.start_escape_radius = 0.3;
  planner.set_params(p);
  const PlanResult r = planner.plan(start, goal);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.path.front().x, start.x);
  ASSERT_GE(r.path.size(), 2u);
  const Cell first = g.world_to_cell(r.path[1].x, r.path[1].y);
  EXPECT_TRUE(planner.is_valid_cell(first.x, first.y));
  EXPECT_LT(distance(r.path[0], r.path[1]), 0.15);
  // Never out of an obstacle cell itself, and never farther than the radius.
  EXPECT_EQ(planner.plan({0.52, 1.0, 0}, goal).status, PlanStatus::kStartInObstacle);
  for (int y = 0; y < 40; ++y) g(14, y) = 100;  // a second wall: the gap has no valid cell
  planner.set_map(g);
  EXPECT_EQ(planner.plan({0.62, 1.0, 0}, goal).status, PlanStatus::kStartInObstacle);
}
