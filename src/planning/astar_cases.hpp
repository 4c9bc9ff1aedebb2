#pragma once
// The UMich botlab A* test cases (data/botlab_astar/, docs/protocol.md §5) and their pass
// rules: a case passes when a path is found that ends in the goal cell with every pose (and every
// point along the segments between poses) clear of cells with log-odds > 0 within the robot radius
// and should_exist is 1, or when no path is found and should_exist is 0.
#include <stdexcept>
#include <string>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"
#include "planning/astar.hpp"

namespace botlab::planning {

struct AStarCase {
  Pose2D start;
  Pose2D goal;
  bool should_exist = false;
};

/// "<count>" then count lines "start_x start_y goal_x goal_y should_exist"; lines after the count
/// are ignored. Throws std::runtime_error naming the file and the line on anything malformed.
std::vector<AStarCase> parse_astar_cases(const std::string& text, const std::string& source = "<poses>");
std::vector<AStarCase> load_astar_cases(const std::string& path);

/// Is every pose of the path, and every point along its segments, clear of cells with
/// log-odds > 0 whose centre lies within `robot_radius` of the cell the point falls in?
bool path_is_safe(const std::vector<Pose2D>& path, const OccupancyGrid& map, double robot_radius,
                  std::string* why = nullptr);

struct AStarCaseResult {
  bool path_found = false;  // a valid path: >= 2 poses, ends in the goal cell, safe
  bool passed = false;
  double micros = 0.0;      // planning time (median over repeats)
  PlanResult plan;
  std::string detail;       // why a returned path was rejected, or the planner's reason
};

AStarCaseResult run_astar_case(AStarPlanner& planner, const OccupancyGrid& map, const AStarCase& test_case,
                               double robot_radius, int repeats = 1);

struct TimingStats {
  int count = 0;
  double min = 0, mean = 0, max = 0, median = 0, stddev = 0;
};
TimingStats timing_stats(std::vector<double> micros);

}  // namespace botlab::planning
