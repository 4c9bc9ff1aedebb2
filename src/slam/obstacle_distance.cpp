#include "slam/obstacle_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/distance_transform.hpp"

namespace botlab::slam {

int32_t nearest_obstacle_bfs(const OccupancyGrid& grid, Cell cell, int threshold, int radius) {
  if (!grid.in_bounds(cell) || radius < 0) return kFar;
  int32_t best = std::numeric_limits<int32_t>::max();
  const int32_t limit = radius * radius;
  for (int ring = 0; ring <= radius; ++ring) {
    if (static_cast<int64_t>(ring) * ring > best) break;  // every cell of this ring is farther
    // The cells at Chebyshev distance `ring`: the square's border.
    for (int dy = -ring; dy <= ring; ++dy) {
      const bool edge_row = dy == -ring || dy == ring;
      const int step = edge_row ? 1 : 2 * ring;
      for (int dx = -ring; dx <= ring; dx += std::max(1, step)) {
        const int x = cell.x + dx, y = cell.y + dy;
        if (!grid.in_bounds(x, y) || grid(x, y) <= threshold) continue;
        best = std::min(best, dx * dx + dy * dy);
      }
    }
  }
  return best <= limit ? best : kFar;
}

int32_t ObstacleDistanceField::squared_distance(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return kFar;
  const uint16_t c = code(x, y);
  return c == far_code() ? kFar : c;
}

void ObstacleDistanceField::compute(const OccupancyGrid& grid, int threshold, int radius) {
  width_ = grid.width();
  height_ = grid.height();
  threshold_ = threshold;
  radius_ = std::clamp(radius, 0, 255);
  d2_.assign(static_cast<size_t>(width_) * static_cast<size_t>(height_), far_code());
  compute_region(grid, 0, 0, width_ - 1, height_ - 1);
}

void ObstacleDistanceField::update(const OccupancyGrid& grid, const CellBox& box) {
  if (grid.width() != width_ || grid.height() != height_) {
    compute(grid, threshold_, radius_);
    return;
  }
  if (box.empty()) return;
  compute_region(grid, std::max(0, box.x0 - radius_), std::max(0, box.y0 - radius_),
                 std::min(width_ - 1, box.x1 + radius_), std::min(height_ - 1, box.y1 + radius_));
}

// Exact squared Euclidean distance transform (common/distance_transform.hpp) over the window that
// holds every obstacle within `radius_` of the target region [x0..x1] x [y0..y1]; only the
// target region is written.
void ObstacleDistanceField::compute_region(const OccupancyGrid& grid, int x0, int y0, int x1, int y1) {
  const int wx0 = std::max(0, x0 - radius_), wy0 = std::max(0, y0 - radius_);
  const int wx1 = std::min(width_ - 1, x1 + radius_), wy1 = std::min(height_ - 1, y1 + radius_);
  const int ww = wx1 - wx0 + 1, wh = wy1 - wy0 + 1;
  constexpr double kInf = std::numeric_limits<double>::infinity();  // no obstacle
  tmp_.assign(static_cast<size_t>(ww) * static_cast<size_t>(wh), kInf);
  const size_t n = static_cast<size_t>(std::max(ww, wh));
  f_.resize(n);
  d_.resize(n);
  z_.resize(n + 1);
  v_.resize(n);
  // Columns.
  for (int x = 0; x < ww; ++x) {
    for (int y = 0; y < wh; ++y) {
      f_[static_cast<size_t>(y)] = grid(wx0 + x, wy0 + y) > threshold_ ? 0.0 : kInf;
    }
    squared_distance_transform_1d(f_.data(), wh, d_.data(), v_.data(), z_.data());
    for (int y = 0; y < wh; ++y) tmp_[static_cast<size_t>(y) * static_cast<size_t>(ww) + static_cast<size_t>(x)] = d_[static_cast<size_t>(y)];
  }
  // Rows, writing the target region.
  const double limit = double(radius_) * radius_;
  for (int y = y0; y <= y1; ++y) {
    const size_t row = static_cast<size_t>(y - wy0) * static_cast<size_t>(ww);
    for (int x = 0; x < ww; ++x) f_[static_cast<size_t>(x)] = tmp_[row + static_cast<size_t>(x)];
    squared_distance_transform_1d(f_.data(), ww, d_.data(), v_.data(), z_.data());
    uint16_t* out = d2_.data() + static_cast<size_t>(y) * static_cast<size_t>(width_);
    for (int x = x0; x <= x1; ++x) {
      const double v = d_[static_cast<size_t>(x - wx0)];
      out[x] = v <= limit ? static_cast<uint16_t>(std::lround(v)) : far_code();
    }
  }
}

}  // namespace botlab::slam
