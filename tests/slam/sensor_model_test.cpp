#include <gtest/gtest.h>

#include <cmath>

#include "common/random.hpp"
#include "slam/sensor_model.hpp"

namespace botlab::slam {
namespace {

OccupancyGrid random_grid(uint64_t seed, int w, int h, double density) {
  Rng rng(seed);
  OccupancyGrid g(w, h, 0.05, -1.0, -2.0, 0);
  for (auto& c : g.cells()) c = static_cast<int8_t>(rng.uniform() < density ? static_cast<int>(rng.below(256)) - 128 : -50);
  return g;
}

TEST(ObstacleDistanceField, EqualsTheBfsSearchEverywhere) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    for (double density : {0.002, 0.02, 0.3}) {
      const OccupancyGrid g = random_grid(seed, 61, 47, density);
      ObstacleDistanceField field;
      field.compute(g, 20, 10);
      for (int y = 0; y < g.height(); ++y) {
        for (int x = 0; x < g.width(); ++x) {
          ASSERT_EQ(field.squared_distance(x, y), nearest_obstacle_bfs(g, {x, y}, 20, 10))
              << "seed " << seed << " density " << density << " cell " << x << "," << y;
        }
      }
    }
  }
}

TEST(ObstacleDistanceField, IncrementalUpdateEqualsRecompute) {
  OccupancyGrid g = random_grid(5, 80, 80, 0.01);
  ObstacleDistanceField field;
  field.compute(g, 20, 10);
  Rng rng(9);
  const auto pos = [&](Rng& r) { return static_cast<int>(r.below(80)); };
  for (int round = 0; round < 20; ++round) {
    CellBox box;
    for (int k = 0; k < 5; ++k) {
      const int x = pos(rng) / 4 + 20, y = pos(rng) / 4 + 30;
      g(x, y) = static_cast<int8_t>(round % 2 ? 100 : -100);
      box.add(x, y);
    }
    field.update(g, box);
    ObstacleDistanceField fresh;
    fresh.compute(g, 20, 10);
    for (int y = 0; y < 80; ++y)
      for (int x = 0; x < 80; ++x) ASSERT_EQ(field.squared_distance(x, y), fresh.squared_distance(x, y));
  }
}

TEST(SensorModel, WeightsEqualTheReportsBfsDefinition) {
  const OccupancyGrid g = random_grid(11, 120, 100, 0.01);
  SensorModelParams sp;
  sp.likelihood_scale = 1.0;  // eq. 31 exactly
  MappingParams mp;
  mp.meters_per_cell = 0.05;
  SensorModel model(sp, mp);
  model.set_map(g);
  LaserScan scan;
  Rng rng(4);
  for (int i = 0; i < 180; ++i) {
    scan.ranges.push_back(static_cast<float>(rng.uniform(0.2, 4.0)));
    scan.thetas.push_back(static_cast<float>(-M_PI + 2 * M_PI * i / 180));
  }
  model.prepare_scan(scan, {0, {}}, {0, {}});
  for (int k = 0; k < 200; ++k) {
    const double x = rng.uniform(-0.5, 4.5), y = rng.uniform(-1.5, 2.5), t = rng.uniform(-M_PI, M_PI);
    const Pose2D pose{x, y, t};
    double reference = 0.0;
    for (size_t i = 0; i < scan.ranges.size(); ++i) {
      const double a = pose.theta + scan.thetas[i];
      const Cell end = g.world_to_cell(pose.x + scan.ranges[i] * std::cos(a), pose.y + scan.ranges[i] * std::sin(a));
      reference += model.ray_log_likelihood(nearest_obstacle_bfs(g, end, sp.occupied_threshold, sp.search_range));
    }
    // Equal up to floating rounding of the end point near a cell border (none expected here).
    ASSERT_NEAR(model.log_likelihood(pose), reference, 1e-9 * std::abs(reference) + 1e-9) << k;
  }
}

TEST(SensorModel, LogSpaceDoesNotUnderflow) {
  OccupancyGrid g(100, 100, 0.05, 0, 0, -100);
  SensorModelParams sp;
  sp.likelihood_scale = 1.0;
  MappingParams mp;
  SensorModel model(sp, mp);
  model.set_map(g);
  LaserScan scan;
  for (int i = 0; i < 2000; ++i) {
    scan.ranges.push_back(1.0f);
    scan.thetas.push_back(static_cast<float>(i * 0.001));
  }
  model.prepare_scan(scan, {0, {}}, {0, {}});
  const double l = model.log_likelihood({2.5, 2.5, 0});
  EXPECT_TRUE(std::isfinite(l));
  EXPECT_LT(l, -1000.0);  // the product of 2000 small probabilities would be 0 in doubles
}

TEST(SensorModel, StrideAndInvalidRays) {
  OccupancyGrid g(100, 100, 0.05, 0, 0, -100);
  SensorModelParams sp;
  sp.ray_stride = 4;
  MappingParams mp;
  SensorModel model(sp, mp);
  model.set_map(g);
  LaserScan scan;
  for (int i = 0; i < 100; ++i) {
    scan.ranges.push_back(i % 8 == 0 ? NAN : 1.0f);
    scan.thetas.push_back(0.0f);
  }
  model.prepare_scan(scan, {0, {}}, {0, {}});
  EXPECT_EQ(model.num_rays(), 12);  // 25 strided rays, the 13 at multiples of 8 are NaN
}

TEST(SensorModel, TruePoseScoresBest) {
  OccupancyGrid g(100, 100, 0.05, 0, 0, -100);
  for (int y = 0; y < 100; ++y) g(80, y) = 100;
  SensorModelParams sp;
  MappingParams mp;
  mp.meters_per_cell = 0.05;
  SensorModel model(sp, mp);
  model.set_map(g);
  LaserScan scan;
  for (int i = -10; i <= 10; ++i) {
    const double a = i * 0.05;
    scan.ranges.push_back(static_cast<float>((4.0 - 2.0) / std::cos(a)));
    scan.thetas.push_back(static_cast<float>(a));
  }
  model.prepare_scan(scan, {0, {}}, {0, {}});
  const double best = model.log_likelihood({2.0, 2.5, 0});
  EXPECT_GT(best, model.log_likelihood({2.1, 2.5, 0}));
  EXPECT_GT(best, model.log_likelihood({1.9, 2.5, 0}));
  EXPECT_GT(model.fit_fraction({2.0, 2.5, 0}, 0.1), 0.9);
  EXPECT_LT(model.fit_fraction({1.0, 2.5, 0}, 0.1), 0.1);
}

}  // namespace
}  // namespace botlab::slam
