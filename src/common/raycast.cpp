#include "common/raycast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace botlab {

RayHit cast_ray(const OccupancyGrid& grid, double x, double y, double angle, double max_range, int occupied_above) {
  RayHit result;
  result.range = max_range;
  if (grid.empty() || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(angle) || !(max_range > 0.0)) {
    return result;
  }
  const double dx = std::cos(angle), dy = std::sin(angle);
  const Point2 g = grid.world_to_grid(x, y);
  const double cell = grid.meters_per_cell();
  // A start farther from the grid than max_range never reaches it; refusing it here also keeps
  // the cell indices below far within int (a hostile pose of 1e30 m would overflow them).
  const double reach = std::min(max_range / cell + 2.0, 1e9);
  if (!(g.x > -reach && g.x < grid.width() + reach && g.y > -reach && g.y < grid.height() + reach)) {
    return result;
  }
  int cx = static_cast<int>(std::floor(g.x));
  int cy = static_cast<int>(std::floor(g.y));
  const int step_x = dx > 0 ? 1 : -1;
  const int step_y = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Distance (m) along the ray to the next vertical / horizontal cell boundary, and per cell.
  const double delta_x = dx != 0.0 ? cell / std::abs(dx) : kInf;
  const double delta_y = dy != 0.0 ? cell / std::abs(dy) : kInf;
  double next_x = dx != 0.0 ? ((dx > 0 ? (cx + 1 - g.x) : (g.x - cx)) * cell) / std::abs(dx) : kInf;
  double next_y = dy != 0.0 ? ((dy > 0 ? (cy + 1 - g.y) : (g.y - cy)) * cell) / std::abs(dy) : kInf;
  double travelled = 0.0;
  // A ray that starts outside the grid and never enters it ends at max_range; bound the loop by
  // the number of boundaries that can be crossed within max_range.
  // (Also at most the boundaries of the box within reach, so a huge max_range stays finite.)
  const int64_t max_steps =
      static_cast<int64_t>(std::min(2.0 * max_range / cell, 2.0 * (4.0 * reach + grid.width() + grid.height()))) + 4;
  for (int64_t i = 0; i < max_steps && travelled <= max_range; ++i) {
    if (grid.in_bounds(cx, cy) && grid(cx, cy) > occupied_above) {
      result.hit = true;
      result.range = travelled;
      result.cell = {cx, cy};
      return result;
    }
    // Outside the grid and moving away from it: nothing more can be hit.
    if ((cx < 0 && dx <= 0) || (cx >= grid.width() && dx >= 0) || (cy < 0 && dy <= 0) ||
        (cy >= grid.height() && dy >= 0)) {
      break;
    }
    if (next_x < next_y) {
      travelled = next_x;
      next_x += delta_x;
      cx += step_x;
    } else {
      travelled = next_y;
      next_y += delta_y;
      cy += step_y;
    }
  }
  return result;
}

}  // namespace botlab
