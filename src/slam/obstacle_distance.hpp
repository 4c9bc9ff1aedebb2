#pragma once
// Distance from each cell to the nearest obstacle (log-odds above a threshold), limited to a
// search radius: the sensor model's "nearest occupied cell" (report §II.C.2.c). Two ways:
// nearest_obstacle_bfs() is the report's definition (breadth-first search in rings of
// precomputed offsets around the end cell), ObstacleDistanceField precomputes the same values
// for every cell with an exact Euclidean distance transform so that a ray costs one lookup.
// Distances are squared, in cells, between cell centres; "none within the radius" is kFar.
#include <cstdint>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "slam/mapping.hpp"

namespace botlab::slam {

inline constexpr int32_t kFar = -1;

/// Squared distance (cells) from `cell` to the nearest cell with value > threshold whose
/// Euclidean distance is at most `radius` cells, or kFar. BFS over Chebyshev rings, stopping at
/// the first ring that cannot hold anything closer than the best found.
int32_t nearest_obstacle_bfs(const OccupancyGrid& grid, Cell cell, int threshold, int radius);

class ObstacleDistanceField {
 public:
  ObstacleDistanceField() = default;

  /// Recomputes every cell.
  void compute(const OccupancyGrid& grid, int threshold, int radius);
  /// Recomputes only what a change within `box` can affect (cells within radius of it).
  void update(const OccupancyGrid& grid, const CellBox& box);

  int width() const { return width_; }
  int height() const { return height_; }
  int radius() const { return radius_; }
  /// The stored value: squared distance in cells, or far_code() for none within the radius.
  uint16_t code(int x, int y) const { return d2_[static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x)]; }
  uint16_t far_code() const { return static_cast<uint16_t>(radius_ * radius_ + 1); }
  /// Squared distance in cells, or kFar (also outside the grid).
  int32_t squared_distance(int x, int y) const;
  const uint16_t* data() const { return d2_.data(); }

 private:
  void compute_region(const OccupancyGrid& grid, int x0, int y0, int x1, int y1);
  int width_ = 0, height_ = 0, threshold_ = 20, radius_ = 10;
  std::vector<uint16_t> d2_;
  // Scratch buffers for the transform (kept to avoid allocation per update).
  std::vector<double> f_, d_, z_, tmp_;
  std::vector<int> v_;
};

}  // namespace botlab::slam
