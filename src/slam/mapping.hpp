#pragma once
// Occupancy grid mapping with int8 log-odds (report §II.C.1): endpoint scoring (+hit_odds on the
// cell a ray ends in) and Bresenham ray tracing (Alg. 1, -miss_odds on every cell the ray passes
// before its end), clamped to -128..127.
#include <cstdint>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "slam/laser_scan.hpp"
#include "slam/slam_params.hpp"

namespace botlab::slam {

/// Alg. 1: the cells from (x0, y0) to (x1, y1), both included, in order.
std::vector<Cell> bresenham(Cell from, Cell to);

/// Bounding box of the cells changed by the last update (inclusive), empty if none.
struct CellBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x1 < x0 || y1 < y0; }
  void add(int x, int y);
};

class Mapper {
 public:
  explicit Mapper(const MappingParams& params, const Pose2D& lidar_in_robot = {});

  /// Integrates one scan observed while the robot moved from `prev` to `cur`.
  void update(OccupancyGrid& grid, const LaserScan& scan, const StampedPose& prev, const StampedPose& cur);
  /// Integrates rays already in world coordinates (no growth).
  void integrate(OccupancyGrid& grid, const std::vector<AdjustedRay>& rays);
  /// Grows the grid to hold the rays (as update() does), then integrates them.
  void add_rays(OccupancyGrid& grid, const std::vector<AdjustedRay>& rays);
  /// The last update()'s rays in the world.
  const std::vector<AdjustedRay>& rays() const { return rays_; }

  const CellBox& changed() const { return changed_; }
  /// True if the last update() grew the grid (cells and origin moved: changed() is meaningless).
  bool grew() const { return grew_; }
  /// Scans whose rays reached beyond the grid and were clipped (growth off or at max_size_m).
  int64_t clipped_scans() const { return clipped_scans_; }
  /// The empty grid these parameters describe.
  static OccupancyGrid make_grid(const MappingParams& params);

 private:
  MappingParams params_;
  Pose2D lidar_;
  std::vector<AdjustedRay> rays_;
  CellBox changed_;
  bool grew_ = false;
  std::vector<uint16_t> stamps_;  // update_once_per_scan: per cell, the last scan that updated it
  uint16_t scan_stamp_ = 0;
  int64_t clipped_scans_ = 0;
};

}  // namespace botlab::slam
