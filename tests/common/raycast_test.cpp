#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/raycast.hpp"

using namespace botlab;

namespace {
// A 4 m x 4 m room at 0.05 m, walls one cell thick on the border, origin (-2, -2).
OccupancyGrid room() {
  OccupancyGrid g(80, 80, 0.05, -2.0, -2.0, -100);
  for (int i = 0; i < 80; ++i) {
    g(i, 0) = g(i, 79) = g(0, i) = g(79, i) = 100;
  }
  return g;
}
}  // namespace

TEST(Raycast, HitsTheWallsOfARoomAtTheAnalyticRange) {
  const OccupancyGrid g = room();
  // The inner faces of the walls are at +-1.95 m.
  EXPECT_NEAR(cast_ray(g, 0, 0, 0, 10).range, 1.95, 1e-9);
  EXPECT_NEAR(cast_ray(g, 0, 0, std::numbers::pi / 2, 10).range, 1.95, 1e-9);
  EXPECT_NEAR(cast_ray(g, 0.5, 0.25, std::numbers::pi, 10).range, 2.45, 1e-9);
  // Diagonal from the centre reaches the corner region: the x or y face, whichever comes first.
  const double a = 0.3;
  EXPECT_NEAR(cast_ray(g, 0, 0, a, 10).range, 1.95 / std::cos(a), 1e-9);
  const RayHit hit = cast_ray(g, 0, 0, 0, 10);
  EXPECT_TRUE(hit.hit);
  EXPECT_EQ(hit.cell, (Cell{79, 40}));
}

TEST(Raycast, MaxRangeAndOutsideTheGrid) {
  const OccupancyGrid g = room();
  const RayHit short_ray = cast_ray(g, 0, 0, 0, 1.0);
  EXPECT_FALSE(short_ray.hit);
  EXPECT_DOUBLE_EQ(short_ray.range, 1.0);
  // From outside, pointing away: nothing.
  EXPECT_FALSE(cast_ray(g, 10, 10, 0, 5).hit);
  // From outside, pointing in: hits the outer face of the wall at x = 2.0.
  EXPECT_NEAR(cast_ray(g, 3, 0, std::numbers::pi, 5).range, 1.0, 1e-9);
  // Inside a wall: range 0.
  EXPECT_DOUBLE_EQ(cast_ray(g, -1.98, 0, 0, 5).range, 0.0);
  EXPECT_FALSE(cast_ray(g, std::nan(""), 0, 0, 5).hit);
}
