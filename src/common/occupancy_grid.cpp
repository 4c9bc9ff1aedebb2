#include "common/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

bool OccupancyGrid::grow_to_include(double min_x, double min_y, double max_x, double max_y, int step_cells,
                                    int64_t max_cells, int8_t fill) {
  if (empty() || !std::isfinite(min_x) || !std::isfinite(min_y) || !std::isfinite(max_x) || !std::isfinite(max_y) ||
      min_x > max_x || min_y > max_y)
    return false;
  const double limit = kMaxCoordinate;  // beyond it, validate() refuses the grid anyway
  if (std::abs(min_x) > limit || std::abs(max_x) > limit || std::abs(min_y) > limit || std::abs(max_y) > limit)
    return false;
  const int64_t step = std::max(1, step_cells);
  // Cells needed beyond each side, from the cell indices integrate() will compute (floor of the
  // grid coordinate), plus one cell so that rounding at a cell boundary cannot leave a point out.
  const Point2 lo = world_to_grid(min_x, min_y), hi = world_to_grid(max_x, max_y);
  auto need = [&](double beyond_cells) {  // beyond_cells > 0: that many cells past the edge
    return beyond_cells <= 0.0 ? int64_t{0} : std::max(step, static_cast<int64_t>(std::ceil(beyond_cells)) + 1);
  };
  const int64_t left = need(-std::floor(lo.x)), bottom = need(-std::floor(lo.y));
  const int64_t right = need(std::floor(hi.x) + 1.0 - width_), top = need(std::floor(hi.y) + 1.0 - height_);
  if (left == 0 && bottom == 0 && right == 0 && top == 0) return false;
  const int64_t w = width_ + left + right, h = height_ + bottom + top;
  if (w > std::numeric_limits<int>::max() || h > std::numeric_limits<int>::max() || w * h > max_cells ||
      w * h > kMaxCells)
    return false;
  const double ox = origin_x_ - static_cast<double>(left) * meters_per_cell_;
  const double oy = origin_y_ - static_cast<double>(bottom) * meters_per_cell_;
  try {
    validate(static_cast<int>(w), static_cast<int>(h), meters_per_cell_, ox, oy);
  } catch (const std::invalid_argument&) {
    return false;
  }
  std::vector<int8_t> grown(static_cast<size_t>(w) * static_cast<size_t>(h), fill);
  for (int y = 0; y < height_; ++y) {
    const auto* src = cells_.data() + static_cast<size_t>(y) * static_cast<size_t>(width_);
    auto* dst = grown.data() + static_cast<size_t>(y + bottom) * static_cast<size_t>(w) + static_cast<size_t>(left);
    std::copy(src, src + width_, dst);
  }
  cells_ = std::move(grown);
  width_ = static_cast<int>(w);
  height_ = static_cast<int>(h);
  origin_x_ = ox;
  origin_y_ = oy;
  return true;
}

}  // namespace botlab
