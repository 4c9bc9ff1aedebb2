#include <gtest/gtest.h>

#include <algorithm>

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
