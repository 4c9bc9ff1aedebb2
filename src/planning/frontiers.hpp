#pragma once
// Frontier detection (report II.E.1): a BFS from the robot's cell over free cells (log-odds < 0)
// marks the frontier cells, unknown cells (log-odds 0) 4-adjacent to a reached free cell; they are
// grouped into 8-connected clusters, each with its centroid and the nearest cell to that
// centroid that the planner can reach from the robot (valid for the planner and connected to the
// robot's cell through valid cells without corner cutting).
#include <optional>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"

namespace botlab::planning {

class AStarPlanner;

struct Frontier {
  std::vector<Cell> cells;
  Point2 centroid;                  // world coordinates
  std::optional<Cell> target_cell;  // nearest reachable valid cell to the centroid
  Point2 target;                    // its centre (valid when target_cell is set)
  double target_to_frontier = 0.0;  // m, from the target to the nearest cell of this frontier
};

struct FrontierParams {
  int min_cells = 1;  // clusters with fewer cells are ignored
};

/// `planner` must hold the same map. A robot outside the map or on a non-free cell starts the
/// BFS from the nearest free cell within 0.3 m (none: no frontiers).
std::vector<Frontier> find_frontiers(const OccupancyGrid& map, const AStarPlanner& planner, const Pose2D& robot,
                                     const FrontierParams& params = {});

}  // namespace botlab::planning
