#pragma once
// Cropping a grid to the part that has been observed (non-zero cells), for pictures of big maps.
#include "common/occupancy_grid.hpp"

namespace botlab {

/// The smallest sub-grid holding every non-zero cell, plus `margin` cells (same world frame).
/// A grid with no observed cell is returned unchanged.
OccupancyGrid crop_to_observed(const OccupancyGrid& grid, int margin = 10);

}  // namespace botlab
