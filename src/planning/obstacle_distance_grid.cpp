#include "planning/obstacle_distance_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/distance_transform.hpp"

namespace botlab::planning {

void ObstacleDistanceGrid::build(const OccupancyGrid& grid, bool unknown_is_obstacle) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  width_ = grid.width();
  height_ = grid.height();
  meters_per_cell_ = grid.meters_per_cell();
  unknown_is_obstacle_ = unknown_is_obstacle;
  const size_t n = static_cast<size_t>(width_) * static_cast<size_t>(height_);
  dist_m_.assign(n, 0.0);
  if (n == 0) {
    return;
  }
  // With the outside as obstacle, transform a grid padded by one obstacle cell on every side.
  const int pad = unknown_is_obstacle ? 1 : 0;
  const int pw = width_ + 2 * pad;
  const int ph = height_ + 2 * pad;
  sq_.assign(static_cast<size_t>(pw) * static_cast<size_t>(ph), pad ? 0.0 : kInf);
  const auto& cells = grid.cells();
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const int8_t c = cells[grid.index(x, y)];
      const bool obstacle = c > 0 || (unknown_is_obstacle && c == 0);
      sq_[static_cast<size_t>(y + pad) * static_cast<size_t>(pw) + static_cast<size_t>(x + pad)] = obstacle ? 0.0 : kInf;
    }
  }
  const int longest = std::max(pw, ph);
  f_.resize(static_cast<size_t>(longest));
  d_.resize(static_cast<size_t>(longest));
  v_.resize(static_cast<size_t>(longest));
  z_.resize(static_cast<size_t>(longest) + 1);
  // Columns, then rows.
  for (int x = 0; x < pw; ++x) {
    for (int y = 0; y < ph; ++y) {
      f_[static_cast<size_t>(y)] = sq_[static_cast<size_t>(y) * static_cast<size_t>(pw) + static_cast<size_t>(x)];
    }
    squared_distance_transform_1d(f_.data(), ph, d_.data(), v_.data(), z_.data());
    for (int y = 0; y < ph; ++y) {
      sq_[static_cast<size_t>(y) * static_cast<size_t>(pw) + static_cast<size_t>(x)] = d_[static_cast<size_t>(y)];
    }
  }
  for (int y = pad; y < ph - pad; ++y) {
    double* row = &sq_[static_cast<size_t>(y) * static_cast<size_t>(pw)];
    squared_distance_transform_1d(row, pw, d_.data(), v_.data(), z_.data());
    for (int x = pad; x < pw - pad; ++x) {
      const double sq = d_[static_cast<size_t>(x)];
      dist_m_[index(x - pad, y - pad)] =
          std::isfinite(sq) ? std::sqrt(sq) * meters_per_cell_ : kInf;
    }
  }
}

}  // namespace botlab::planning
