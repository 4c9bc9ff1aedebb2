#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/random.hpp"
#include "common/distance_transform.hpp"
#include "planning/obstacle_distance_grid.hpp"
#include "test_grids.hpp"

using namespace botlab;
using namespace botlab::planning;

namespace {

double brute_force(const OccupancyGrid& g, int x, int y, bool unknown_is_obstacle) {
  double best = std::numeric_limits<double>::infinity();
  for (int oy = 0; oy < g.height(); ++oy) {
    for (int ox = 0; ox < g.width(); ++ox) {
      const int8_t v = g(ox, oy);
      if (v > 0 || (unknown_is_obstacle && v == 0)) {
        best = std::min(best, std::hypot(ox - x, oy - y));
      }
    }
  }
  if (unknown_is_obstacle) {  // the outside: cells at x = -1, x = w, y = -1, y = h
    best = std::min({best, static_cast<double>(x + 1), static_cast<double>(g.width() - x),
                     static_cast<double>(y + 1), static_cast<double>(g.height() - y)});
  }
  return best * g.meters_per_cell();
}

}  // namespace

TEST(ObstacleDistanceGrid, MatchesBruteForceOnRandomGrids) {
  Rng rng(42);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 1 + static_cast<int>(rng.below(40)), h = 1 + static_cast<int>(rng.below(40));
    const double p_occ = (rng.below(100)) / 400.0;
    const double p_unk = (rng.below(100)) / 400.0;
    const OccupancyGrid g = test_grids::random_grid(rng, w, h, p_occ, p_unk, trial % 2 ? 0.05 : 0.1);
    for (bool unknown : {true, false}) {
      ObstacleDistanceGrid d(g, unknown);
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const double expected = brute_force(g, x, y, unknown);
          if (std::isinf(expected)) {
            EXPECT_TRUE(std::isinf(d.distance(x, y)));
          } else {
            ASSERT_NEAR(d.distance(x, y), expected, 1e-12) << "trial " << trial << " cell " << x << "," << y;
          }
        }
      }
    }
  }
}

TEST(ObstacleDistanceGrid, IsExactEuclideanNotChamfer) {
  // One obstacle; a cell at (3, 4) cells from it is exactly 5 cells away (a chamfer metric says 5.24).
  OccupancyGrid g(20, 20, 0.05, 0, 0, -100);
  g(2, 3) = 100;
  ObstacleDistanceGrid d(g, false);
  EXPECT_NEAR(d.distance(5, 7), 0.25, 1e-12);
  EXPECT_EQ(d.distance(2, 3), 0.0);
  EXPECT_NEAR(d.distance(3, 4), 0.05 * std::sqrt(2.0), 1e-12);
}

TEST(ObstacleDistanceGrid, UnknownCellsAndTheOutsideAreObstaclesByDefault) {
  OccupancyGrid g(10, 10, 0.1, 0, 0, -100);
  g(5, 5) = 0;
  ObstacleDistanceGrid d(g);
  EXPECT_EQ(d.distance(5, 5), 0.0);
  EXPECT_NEAR(d.distance(0, 0), 0.1, 1e-12);  // next to the outside
  ObstacleDistanceGrid free_unknown(g, false);
  EXPECT_TRUE(std::isinf(free_unknown.distance(0, 0)));  // no obstacle anywhere
  EXPECT_EQ(d.distance(-1, 3), 0.0);  // out of bounds reads as an obstacle
}

TEST(ObstacleDistanceGrid, OneDimensionalTransform) {
  const double inf = std::numeric_limits<double>::infinity();
  const double f[6] = {inf, 0.0, inf, inf, inf, 4.0};
  double d[6];
  int v[6];
  double z[7];
  botlab::squared_distance_transform_1d(f, 6, d, v, z);
  const double expected[6] = {1, 0, 1, 4, 5, 4};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(d[i], expected[i]) << i;
  }
  const double none[3] = {inf, inf, inf};
  botlab::squared_distance_transform_1d(none, 3, d, v, z);
  EXPECT_TRUE(std::isinf(d[0]) && std::isinf(d[2]));
}

TEST(ObstacleDistanceGrid, EmptyGridIsHarmless) {
  ObstacleDistanceGrid d{OccupancyGrid{}};
  EXPECT_EQ(d.width(), 0);
  EXPECT_EQ(d.distance(0, 0), 0.0);
}
