#include "common/grid_crop.hpp"

#include <algorithm>

namespace botlab {

OccupancyGrid crop_to_observed(const OccupancyGrid& grid, int margin) {
  int x0 = grid.width(), y0 = grid.height(), x1 = -1, y1 = -1;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (grid(x, y) == 0) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return grid;
  x0 = std::max(0, x0 - margin);
  y0 = std::max(0, y0 - margin);
  x1 = std::min(grid.width() - 1, x1 + margin);
  y1 = std::min(grid.height() - 1, y1 + margin);
  const Point2 corner = grid.cell_center(x0, y0);
  const double s = grid.meters_per_cell();
  OccupancyGrid out(x1 - x0 + 1, y1 - y0 + 1, s, corner.x - s / 2, corner.y - s / 2, 0);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) out(x - x0, y - y0) = grid(x, y);
  return out;
}

}  // namespace botlab
