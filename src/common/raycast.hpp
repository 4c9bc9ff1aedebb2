#pragma once
// Exact ray casting on an occupancy grid (Amanatides & Woo grid traversal): the distance from a
// point along a heading to the boundary of the first cell whose log-odds exceed a threshold.
// Used by the simulated lidar and by tests that need synthetic scans of a known map.
#include "common/occupancy_grid.hpp"

namespace botlab {

struct RayHit {
  bool hit = false;      // false: nothing within max_range (range == max_range then)
  double range = 0.0;    // m
  Cell cell;             // the occupied cell hit (valid when hit)
};

/// Casts from (x, y) along `angle` up to `max_range`. Cells with value > `occupied_above` block
/// the ray; cells outside the grid do not. A start inside an occupied cell hits at range 0.
RayHit cast_ray(const OccupancyGrid& grid, double x, double y, double angle, double max_range,
                int occupied_above = 0);

}  // namespace botlab
