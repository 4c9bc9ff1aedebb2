#include "slam/mapping.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace botlab::slam {

std::vector<Cell> bresenham(Cell from, Cell to) {
  std::vector<Cell> points;
  const int dx = std::abs(to.x - from.x), dy = std::abs(to.y - from.y);
  const int sx = to.x > from.x ? 1 : (to.x < from.x ? -1 : 0);
  const int sy = to.y > from.y ? 1 : (to.y < from.y ? -1 : 0);
  int err = dx - dy;
  Cell c = from;
  points.reserve(static_cast<size_t>(std::max(dx, dy)) + 1);
  points.push_back(c);
  while (!(c == to)) {
    const int e2 = 2 * err;
    if (e2 > -dy) {
      err -= dy;
      c.x += sx;
    }
    if (e2 < dx) {
      err += dx;
      c.y += sy;
    }
    points.push_back(c);
  }
  return points;
}

void CellBox::add(int x, int y) {
  if (empty()) {
    x0 = x1 = x;
    y0 = y1 = y;
    return;
  }
  x0 = std::min(x0, x);
  x1 = std::max(x1, x);
  y0 = std::min(y0, y);
  y1 = std::max(y1, y);
}

Mapper::Mapper(const MappingParams& params, const Pose2D& lidar_in_robot) : params_(params), lidar_(lidar_in_robot) {}

OccupancyGrid Mapper::make_grid(const MappingParams& p) {
  const int w = static_cast<int>(std::lround(p.width_m / p.meters_per_cell));
  const int h = static_cast<int>(std::lround(p.height_m / p.meters_per_cell));
  return OccupancyGrid(w, h, p.meters_per_cell, p.origin_x, p.origin_y, 0);
}

void Mapper::update(OccupancyGrid& grid, const LaserScan& scan, const StampedPose& prev, const StampedPose& cur) {
  adjust_scan(scan, prev, cur, lidar_, params_.min_laser_distance, params_.max_laser_distance,
              params_.clear_beyond_max, 1, rays_);
  add_rays(grid, rays_);
}

void Mapper::add_rays(OccupancyGrid& grid, const std::vector<AdjustedRay>& rays) {
  grew_ = false;
  if (!rays.empty()) {
    double x0 = rays.front().origin.x, x1 = x0, y0 = rays.front().origin.y, y1 = y0;
    for (const AdjustedRay& r : rays) {
      x0 = std::min({x0, r.origin.x, r.end.x});
      x1 = std::max({x1, r.origin.x, r.end.x});
      y0 = std::min({y0, r.origin.y, r.end.y});
      y1 = std::max({y1, r.origin.y, r.end.y});
    }
    const double s = grid.meters_per_cell();
    const bool inside = x0 >= grid.origin_x() && y0 >= grid.origin_y() && x1 < grid.origin_x() + grid.width() * s &&
                        y1 < grid.origin_y() + grid.height() * s;
    if (!inside) {
      if (params_.grow) {
        const double side = params_.max_size_m / s;
        const auto max_cells = static_cast<int64_t>(std::min(side * side, static_cast<double>(OccupancyGrid::kMaxCells)));
        const int step = static_cast<int>(std::clamp(params_.grow_step_m / s, 1.0, 1e6));
        grew_ = grid.grow_to_include(x0, y0, x1, y1, step, max_cells) ||
                grid.grow_to_include(x0, y0, x1, y1, 1, max_cells);  // near the limit: no more than needed
      }
      if (!grew_) ++clipped_scans_;
    }
  }
  integrate(grid, rays);
}

void Mapper::integrate(OccupancyGrid& grid, const std::vector<AdjustedRay>& rays) {
  changed_ = CellBox{};
  const int hit = std::clamp(params_.hit_odds, 0, 255);
  const int miss = std::clamp(params_.miss_odds, 0, 255);
  int8_t* cells = grid.cells().data();
  const int w = grid.width(), h = grid.height();
  // Once per scan: a cell is updated at most once by a scan, a hit before a miss. The stamp of a
  // cell is the number of the scan that last updated it.
  const bool once = params_.update_once_per_scan;
  if (once) {
    if (stamps_.size() != grid.cells().size() || scan_stamp_ == UINT16_MAX) {
      stamps_.assign(grid.cells().size(), 0);
      scan_stamp_ = 0;
    }
    ++scan_stamp_;
    for (const AdjustedRay& ray : rays) {
      const Cell b = grid.world_to_cell(ray.end.x, ray.end.y);
      if (!ray.hit || !grid.in_bounds(b)) continue;
      const size_t i = grid.index(b.x, b.y);
      if (stamps_[i] == scan_stamp_) continue;
      stamps_[i] = scan_stamp_;
      cells[i] = static_cast<int8_t>(std::min(127, cells[i] + hit));
      changed_.add(b.x, b.y);
    }
  }
  for (const AdjustedRay& ray : rays) {
    const Cell a = grid.world_to_cell(ray.origin.x, ray.origin.y);
    const Cell b = grid.world_to_cell(ray.end.x, ray.end.y);
    // Bresenham (Alg. 1) walked in place: every cell before the end is free space.
    const int dx = std::abs(b.x - a.x), dy = std::abs(b.y - a.y);
    if (dx > 4 * (w + h) || dy > 4 * (w + h)) continue;  // absurd geometry (origin far outside)
    const int sx = b.x > a.x ? 1 : (b.x < a.x ? -1 : 0);
    const int sy = b.y > a.y ? 1 : (b.y < a.y ? -1 : 0);
    int err = dx - dy;
    int x = a.x, y = a.y;
    while (x != b.x || y != b.y) {
      if (x >= 0 && y >= 0 && x < w && y < h) {
        const size_t i = static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
        if (!once || stamps_[i] != scan_stamp_) {
          if (once) stamps_[i] = scan_stamp_;
          cells[i] = static_cast<int8_t>(std::max(-128, cells[i] - miss));
          changed_.add(x, y);
        }
      }
      const int e2 = 2 * err;
      if (e2 > -dy) {
        err -= dy;
        x += sx;
      }
      if (e2 < dx) {
        err += dx;
        y += sy;
      }
    }
    if (!once && ray.hit && grid.in_bounds(b)) {
      int8_t& v = cells[grid.index(b.x, b.y)];
      v = static_cast<int8_t>(std::min(127, v + hit));
      changed_.add(b.x, b.y);
    }
  }
}

}  // namespace botlab::slam
