#include "common/occupancy_grid.hpp"

#include <cmath>
#include <string>

namespace botlab {

OccupancyGrid::OccupancyGrid(int width, int height, double meters_per_cell, double origin_x, double origin_y,
                             int8_t fill)
    : width_(width), height_(height), meters_per_cell_(meters_per_cell), origin_x_(origin_x), origin_y_(origin_y) {
  validate(width, height, meters_per_cell, origin_x, origin_y);
  cells_.assign(static_cast<size_t>(width) * static_cast<size_t>(height), fill);
}

void OccupancyGrid::validate(int width, int height, double meters_per_cell, double origin_x, double origin_y) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("grid size must be positive, got " + std::to_string(width) + " x " +
                                std::to_string(height));
  }
  if (static_cast<int64_t>(width) * static_cast<int64_t>(height) > kMaxCells) {
    throw std::invalid_argument("grid of " + std::to_string(width) + " x " + std::to_string(height) +
                                " cells is larger than the limit of " + std::to_string(kMaxCells));
  }
  if (!(meters_per_cell > 0.0) || !std::isfinite(meters_per_cell)) {
    throw std::invalid_argument("meters_per_cell must be positive and finite");
  }
  if (!(meters_per_cell >= kMinCellSize && meters_per_cell <= kMaxCellSize)) {
    throw std::invalid_argument("meters_per_cell " + std::to_string(meters_per_cell) + " is outside [" +
                                std::to_string(kMinCellSize) + ", " + std::to_string(kMaxCellSize) + "] m");
  }
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) {
    throw std::invalid_argument("grid origin must be finite");
  }
  const double far_x = origin_x + width * meters_per_cell, far_y = origin_y + height * meters_per_cell;
  if (!(std::abs(origin_x) <= kMaxCoordinate && std::abs(origin_y) <= kMaxCoordinate &&
        std::abs(far_x) <= kMaxCoordinate && std::abs(far_y) <= kMaxCoordinate)) {
    throw std::invalid_argument("grid from (" + std::to_string(origin_x) + ", " + std::to_string(origin_y) +
                                ") to (" + std::to_string(far_x) + ", " + std::to_string(far_y) +
                                ") reaches beyond +-" + std::to_string(kMaxCoordinate) + " m");
  }
}

Cell OccupancyGrid::world_to_cell(double x, double y) const {
  const Point2 g = world_to_grid(x, y);
  // Clamp before converting so that far-away or non-finite points stay out of bounds safely.
  auto to_int = [](double v) {
    if (!(v > -1e9)) return -1000000000;
    if (!(v < 1e9)) return 1000000000;
    return static_cast<int>(std::floor(v));
  };
  return {to_int(g.x), to_int(g.y)};
}

Point2 OccupancyGrid::world_to_grid(double x, double y) const {
  return {(x - origin_x_) / meters_per_cell_, (y - origin_y_) / meters_per_cell_};
}

Point2 OccupancyGrid::cell_center(int x, int y) const {
  return {origin_x_ + (x + 0.5) * meters_per_cell_, origin_y_ + (y + 0.5) * meters_per_cell_};
}

void OccupancyGrid::fill(int8_t value) { std::fill(cells_.begin(), cells_.end(), value); }

}  // namespace botlab
