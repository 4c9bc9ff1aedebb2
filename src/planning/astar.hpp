#pragma once
// The botlab path planner (report eqs. 33-39): A* on the occupancy grid with the obstacle
// distance grid's safety cost. Moves cost 1 and sqrt(2) (in cells); entering a cell whose
// obstacle distance d < maxDistanceWithCost adds (maxDistanceWithCost - d)^distanceCostExponent;
// cells with d <= minDistanceToObstacle are invalid; no corner cutting; Euclidean heuristic.
// The cell path is pruned to the waypoints where the direction changes (eq. 39). The result
// path starts with the start pose itself and ends with the goal pose. A failed plan returns just
// the start pose (as the real stack does) and a reason.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/plausibility.hpp"
#include "common/pose2d.hpp"
#include "planning/grid_search.hpp"
#include "planning/obstacle_distance_grid.hpp"

namespace botlab::planning {

/// Section `planning` of config/botlab.yaml.
struct SearchParams {
  double min_distance_to_obstacle = 0.1;  // m, the robot radius: cells at or below it are invalid
  double max_distance_with_cost = 1.0;    // m, 10x the robot radius: the safety cost reaches this far
  double distance_cost_exponent = 1.0;    // alpha in (d_max - d_obs)^alpha
  bool unknown_is_obstacle = true;        // unknown cells (log-odds 0) and the outside are obstacles
  double start_escape_radius = 0.0;       // m; > 0: a start too close to (not in) an obstacle first
                                          // moves to the nearest valid cell within this radius
  PlausibleLimits plausible;              // poses and goals outside are refused by the programs

  template <class V>
  void visit(V& v) {
    v("min_distance_to_obstacle", min_distance_to_obstacle, "m; cells this close to an obstacle are invalid");
    v("max_distance_with_cost", max_distance_with_cost, "m; cells closer than this pay a safety cost");
    v("distance_cost_exponent", distance_cost_exponent, "exponent of the safety cost (d_max - d)^alpha");
    v("unknown_is_obstacle", unknown_is_obstacle, "treat unknown cells (log-odds 0) as obstacles");
    v("start_escape_radius", start_escape_radius,
      "m; if > 0, a start too close to an obstacle (but not in one) escapes to the nearest valid cell this near");
    v.section("plausible", plausible);
  }
};

enum class PlanStatus {
  kOk,
  kInvalidInput,       // NaN/inf pose, empty map, bad parameters
  kStartOutsideMap,
  kGoalOutsideMap,
  kStartInObstacle,    // in an obstacle cell or closer than min_distance_to_obstacle
  kGoalInObstacle,
  kNoPath,
};
const char* to_string(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kInvalidInput;
  std::string reason;           // human-readable, names the pose and the problem
  std::vector<Pose2D> path;     // start first; just the start pose on failure
  double cost = 0.0;            // g of the goal cell
  int64_t expansions = 0;
  int num_cells = 0;            // cells on the unpruned path
  bool ok() const { return status == PlanStatus::kOk; }
};

class AStarPlanner {
 public:
  explicit AStarPlanner(SearchParams params = {}) : params_(params) {}
  const SearchParams& params() const { return params_; }
  void set_params(const SearchParams& params);

  /// Sets the map: rebuilds the obstacle distance grid and the search grid.
  void set_map(const OccupancyGrid& grid);
  bool has_map() const { return !geometry_.empty(); }
  const OccupancyGrid& map() const { return geometry_; }
  const ObstacleDistanceGrid& distances() const { return distances_; }

  /// Is the cell valid for the robot (in bounds and farther than min_distance_to_obstacle)?
  bool is_valid_cell(int x, int y) const;
  /// One byte per map cell (row-major, as OccupancyGrid::index): 1 where is_valid_cell holds.
  const std::vector<uint8_t>& valid_cells() const { return valid_; }
  /// Is every cell crossed by the straight segments of `path` valid? (for re-planning on map change;
  /// the first pose is skipped up to the first valid cell so a robot slightly off the path passes)
  bool is_path_valid(const std::vector<Pose2D>& path) const;

  PlanResult plan(const Pose2D& start, const Pose2D& goal);

 private:
  void rebuild_search_grid();
  PlanResult fail(const Pose2D& start, PlanStatus status, std::string reason) const;
  std::optional<Cell> escape_cell(Cell start) const;

  SearchParams params_;
  OccupancyGrid geometry_;  // the map (kept for world <-> cell conversion)
  ObstacleDistanceGrid distances_;
  std::vector<uint8_t> valid_;
  std::vector<double> cost_;
  GridSearch search_;
};

/// Keeps the first and last cell and every cell where the move direction changes (eq. 39:
/// consecutive moves (dx1, dy1), (dx2, dy2) are collinear when dx1*dy2 == dy1*dx2).
std::vector<Cell> prune_collinear(const std::vector<Cell>& cells);

}  // namespace botlab::planning
