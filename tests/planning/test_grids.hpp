#pragma once
// Helpers shared by the planning tests: random and hand-drawn grids.
#include <string>
#include <vector>

#include "common/random.hpp"
#include "common/occupancy_grid.hpp"

namespace botlab::planning::test_grids {

/// Cells: '#' occupied (100), '.' free (-100), '?' unknown (0); rows top (max y) first.
inline OccupancyGrid grid_from_rows(const std::vector<std::string>& rows, double mpc = 0.05, double ox = 0.0,
                                    double oy = 0.0) {
  const int h = static_cast<int>(rows.size());
  const int w = static_cast<int>(rows.front().size());
  OccupancyGrid g(w, h, mpc, ox, oy);
  for (int r = 0; r < h; ++r) {
    for (int x = 0; x < w; ++x) {
      const char c = rows[static_cast<size_t>(r)][static_cast<size_t>(x)];
      g(x, h - 1 - r) = c == '#' ? 100 : c == '.' ? -100 : 0;
    }
  }
  return g;
}

inline OccupancyGrid random_grid(Rng& rng, int w, int h, double p_occupied, double p_unknown,
                                 double mpc = 0.05) {
  OccupancyGrid g(w, h, mpc, -0.5 * w * mpc, -0.5 * h * mpc);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double r = rng.uniform();
      g(x, y) = r < p_occupied ? 100 : r < p_occupied + p_unknown ? 0 : -100;
    }
  }
  return g;
}

}  // namespace botlab::planning::test_grids
