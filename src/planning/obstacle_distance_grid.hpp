#pragma once
// Distance in metres from every cell of an occupancy grid to the nearest obstacle cell, exact
// Euclidean between cell centres (the 1-D transform of common/distance_transform.hpp, one pass per
// axis). Obstacles are cells with log-odds > 0 and, when unknown_is_obstacle is set, unknown cells
// (0); the area outside the grid is then unknown too and counts as an obstacle (a cell on the
// border is one cell from it).
#include <cstdint>
#include <vector>

#include "common/occupancy_grid.hpp"

namespace botlab::planning {

class ObstacleDistanceGrid {
 public:
  ObstacleDistanceGrid() = default;
  explicit ObstacleDistanceGrid(const OccupancyGrid& grid, bool unknown_is_obstacle = true) {
    build(grid, unknown_is_obstacle);
  }

  /// Recomputes the distances for `grid` (reuses storage).
  void build(const OccupancyGrid& grid, bool unknown_is_obstacle = true);

  int width() const { return width_; }
  int height() const { return height_; }
  double meters_per_cell() const { return meters_per_cell_; }
  bool unknown_is_obstacle() const { return unknown_is_obstacle_; }
  bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  /// Metres to the nearest obstacle cell centre (0 in an obstacle). Huge (infinity) when the grid
  /// has no obstacle at all. Out of bounds: 0.
  double distance(int x, int y) const {
    return in_bounds(x, y) ? dist_m_[index(x, y)] : 0.0;
  }
  const std::vector<double>& distances() const { return dist_m_; }
  size_t index(int x, int y) const { return static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x); }

 private:
  int width_ = 0;
  int height_ = 0;
  double meters_per_cell_ = 0.05;
  bool unknown_is_obstacle_ = true;
  std::vector<double> dist_m_;
  // Scratch space for the transform.
  std::vector<double> sq_, f_, d_, z_;
  std::vector<int> v_;
};

}  // namespace botlab::planning
