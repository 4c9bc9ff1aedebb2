#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "slam/mapping.hpp"

namespace botlab::slam {
namespace {

MappingParams small_params() {
  MappingParams p;
  p.width_m = 4.0;
  p.height_m = 4.0;
  p.meters_per_cell = 0.05;
  p.origin_x = -2.0;
  p.origin_y = -2.0;
  return p;
}

LaserScan one_ray(float range, float theta = 0.0f) {
  LaserScan s;
  s.utime = 1000;
  s.ranges = {range};
  s.thetas = {theta};
  s.times = {1000};
  return s;
}

TEST(Bresenham, MatchesAlgorithmOneOnAllOctants) {
  for (int dx = -5; dx <= 5; ++dx) {
    for (int dy = -5; dy <= 5; ++dy) {
      const auto cells = bresenham({0, 0}, {dx, dy});
      ASSERT_EQ(cells.front(), (Cell{0, 0}));
      ASSERT_EQ(cells.back(), (Cell{dx, dy}));
      EXPECT_EQ(static_cast<int>(cells.size()), std::max(std::abs(dx), std::abs(dy)) + 1);
      for (size_t i = 1; i < cells.size(); ++i) {  // 8-connected, no repeats
        EXPECT_LE(std::abs(cells[i].x - cells[i - 1].x), 1);
        EXPECT_LE(std::abs(cells[i].y - cells[i - 1].y), 1);
        EXPECT_FALSE(cells[i] == cells[i - 1]);
      }
    }
  }
}

TEST(Mapper, EndpointHitAndFreeTrace) {
  const auto p = small_params();
  Mapper mapper(p);
  OccupancyGrid grid = Mapper::make_grid(p);
  const StampedPose pose{1000, {0.01, 0.01, 0.0}};
  mapper.update(grid, one_ray(1.0f), pose, pose);
  const Cell end = grid.world_to_cell(1.01, 0.01);
  EXPECT_EQ(grid.at(end), 3);
  for (int x = grid.world_to_cell(0.01, 0.01).x; x < end.x; ++x) EXPECT_EQ(grid(x, end.y), -2) << x;
  EXPECT_EQ(grid(end.x + 1, end.y), 0);
}

TEST(Mapper, AScanUpdatesEachCellOnceAHitBeforeAMiss) {
  // Four rays end in one cell and cross the same free cells: once per scan (the default) that
  // cell gains hit_odds once and each free cell loses miss_odds once; per ray they count four
  // times. A cell one ray ends in and another crosses is a hit.
  LaserScan scan;
  scan.utime = 1000;
  scan.ranges = {1.0f, 1.001f, 1.002f, 1.003f, 0.55f};
  scan.thetas = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
  scan.times = {1000, 1000, 1000, 1000, 1000};
  const StampedPose pose{1000, {0.01, 0.01, 0.0}};
  for (const bool once : {true, false}) {
    auto p = small_params();
    p.update_once_per_scan = once;
    Mapper mapper(p);
    OccupancyGrid grid = Mapper::make_grid(p);
    mapper.update(grid, scan, pose, pose);
    const int n = once ? 1 : 4;
    EXPECT_EQ(grid.at(grid.world_to_cell(1.01, 0.01)), 3 * n) << once;
    EXPECT_EQ(grid.at(grid.world_to_cell(0.3, 0.01)), -2 * (once ? 1 : 5)) << once;
    EXPECT_EQ(grid.at(grid.world_to_cell(0.56, 0.01)), once ? 3 : 3 - 2 * 4) << once;
  }
}

TEST(Mapper, ClampsToInt8Range) {
  auto p = small_params();
  p.hit_odds = 100;
  p.miss_odds = 100;
  Mapper mapper(p);
  OccupancyGrid grid = Mapper::make_grid(p);
  const StampedPose pose{1000, {0.01, 0.01, 0.0}};
  for (int i = 0; i < 5; ++i) mapper.update(grid, one_ray(1.0f), pose, pose);
  EXPECT_EQ(grid.at(grid.world_to_cell(1.01, 0.01)), 127);
  EXPECT_EQ(grid.at(grid.world_to_cell(0.5, 0.01)), -128);
}

TEST(Mapper, InvalidAndShortRaysLeaveTheMapAlone) {
  const auto p = small_params();
  Mapper mapper(p);
  OccupancyGrid grid = Mapper::make_grid(p);
  const StampedPose pose{1000, {0.01, 0.01, 0.0}};
  for (float r : {0.0f, -1.0f, 0.05f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    mapper.update(grid, one_ray(r), pose, pose);
  }
  LaserScan bad_theta = one_ray(1.0f, std::numeric_limits<float>::quiet_NaN());
  mapper.update(grid, bad_theta, pose, pose);
  for (int8_t v : grid.cells()) ASSERT_EQ(v, 0);
}

TEST(Mapper, BeyondMaxClearsButNeverMarksOccupied) {
  auto p = small_params();
  p.max_laser_distance = 1.0;
  Mapper mapper(p);
  OccupancyGrid grid = Mapper::make_grid(p);
  const StampedPose pose{1000, {0.01, 0.01, 0.0}};
  mapper.update(grid, one_ray(30.0f), pose, pose);
  int occupied = 0, free = 0;
  for (int8_t v : grid.cells()) {
    occupied += v > 0;
    free += v < 0;
  }
  EXPECT_EQ(occupied, 0);
  EXPECT_EQ(free, 20);  // 1 m at 0.05 m
  p.clear_beyond_max = false;
  Mapper strict(p);
  OccupancyGrid g2 = Mapper::make_grid(p);
  strict.update(g2, one_ray(30.0f), pose, pose);
  for (int8_t v : g2.cells()) ASSERT_EQ(v, 0);
}

TEST(Mapper, WithoutGrowthRaysLeavingTheGridAreClippedAndCounted) {
  auto p = small_params();
  p.grow = false;
  Mapper mapper(p);
  OccupancyGrid grid = Mapper::make_grid(p);
  const StampedPose pose{1000, {1.9, 0.0, 0.0}};
  mapper.update(grid, one_ray(5.0f), pose, pose);  // end far outside: no crash, cells inside freed
  EXPECT_EQ(grid.at(grid.world_to_cell(1.97, 0.0)), -2);
  EXPECT_EQ(grid.width(), 80);
  EXPECT_FALSE(mapper.grew());
  EXPECT_EQ(mapper.clipped_scans(), 1);
}

TEST(Mapper, TheMapGrowsToHoldARayLeavingIt) {
  auto p = small_params();
  p.grow_step_m = 1.0;
  Mapper mapper(p);
  OccupancyGrid grid = Mapper::make_grid(p);
  const StampedPose pose{1000, {1.9, 0.01, 0.0}};
  mapper.update(grid, one_ray(5.0f), pose, pose);  // ends at x = 6.9, 4.9 m beyond the grid
  EXPECT_TRUE(mapper.grew());
  EXPECT_EQ(mapper.clipped_scans(), 0);
  EXPECT_DOUBLE_EQ(grid.origin_x(), -2.0);  // grew on the right only
  EXPECT_DOUBLE_EQ(grid.origin_y(), -2.0);
  EXPECT_EQ(grid.height(), 80);
  EXPECT_GE(grid.width() * grid.meters_per_cell(), 8.9);
  EXPECT_EQ(grid.at(grid.world_to_cell(6.9, 0.01)), 3);  // the hit is in the map
  EXPECT_EQ(grid.at(grid.world_to_cell(4.0, 0.01)), -2);
  // Behind the robot: growth of at least grow_step_m (1 m = 20 cells) on the left.
  const int width = grid.width();
  mapper.update(grid, one_ray(4.52f, static_cast<float>(M_PI)), pose, pose);  // ends at x = -2.62
  EXPECT_TRUE(mapper.grew());
  EXPECT_NEAR(grid.origin_x(), -3.0, 1e-9);
  EXPECT_EQ(grid.width(), width + 20);
  EXPECT_EQ(grid.at(grid.world_to_cell(6.9, 0.01)), 3);  // earlier cells kept their places
  EXPECT_EQ(grid.at(grid.world_to_cell(-2.62, 0.01)), 3);
  // Inside: no growth.
  mapper.update(grid, one_ray(1.0f), pose, pose);
  EXPECT_FALSE(mapper.grew());
}

TEST(Mapper, GrowthStopsAtMaxSizeAndTheRestIsClipped) {
  auto p = small_params();
  p.max_size_m = 5.0;  // 25 m^2 (10,000 cells) at most
  Mapper mapper(p);
  OccupancyGrid grid = Mapper::make_grid(p);
  const StampedPose pose{1000, {0.0, 0.01, 0.0}};
  mapper.update(grid, one_ray(11.0f), pose, pose);  // would need 13 x 4 m
  EXPECT_FALSE(mapper.grew());
  EXPECT_EQ(mapper.clipped_scans(), 1);
  EXPECT_EQ(grid.width(), 80);
  mapper.update(grid, one_ray(4.0f), pose, pose);  // 6.1 x 4 m fits (the 5 m step would not)
  EXPECT_TRUE(mapper.grew());
  EXPECT_EQ(grid.at(grid.world_to_cell(4.0, 0.01)), 3);
  EXPECT_LE(grid.num_cells(), 100 * 100);
}

TEST(MovingScan, EachRayUsesThePoseAtItsTime) {
  // The robot moves 1 m along +x during the scan; two rays pointing +y at the start and end.
  LaserScan s;
  s.ranges = {1.0f, 1.0f};
  s.thetas = {static_cast<float>(M_PI / 2), static_cast<float>(M_PI / 2)};
  s.times = {0, 1000};
  s.utime = 1000;
  std::vector<AdjustedRay> rays;
  adjust_scan(s, {0, {0, 0, 0}}, {1000, {1.0, 0, 0}}, {}, 0.1, 10.0, true, 1, rays);
  ASSERT_EQ(rays.size(), 2u);
  EXPECT_NEAR(rays[0].origin.x, 0.0, 1e-9);
  EXPECT_NEAR(rays[1].origin.x, 1.0, 1e-9);
  EXPECT_NEAR(rays[0].end.y, 1.0, 1e-9);
  EXPECT_NEAR(rays[1].end.x, 1.0, 1e-6);
  // Heading is interpolated as well (shortest arc across the wrap).
  adjust_scan(s, {0, {0, 0, 3.0}}, {1000, {0, 0, -3.0}}, {}, 0.1, 10.0, true, 1, rays);
  const double h1 = std::atan2(rays[1].end.y, rays[1].end.x);
  EXPECT_NEAR(wrap_angle(h1 - (-3.0 + M_PI / 2)), 0.0, 1e-6);
}

}  // namespace
}  // namespace botlab::slam

#include <mbot_lcm_msgs/lidar_t.hpp>

#include "slam/slam_system.hpp"

namespace botlab::slam {
namespace {

TEST(ScanFromLcm, BadArraysAndRayTimes) {
  mbot_lcm_msgs::lidar_t m;
  m.utime = 5'000'000;
  m.num_ranges = 3;
  m.ranges = {1, 2, 3};
  m.thetas = {0, 1, 2};
  m.times = {4'900'000, 4'950'000, 5'000'000};
  m.intensities = {0, 0, 0};
  int64_t bad = 0;
  EXPECT_EQ(scan_from_lcm(m, &bad).times.size(), 3u);
  EXPECT_EQ(bad, 0);
  m.times = {4'900'000, 4'800'000, 5'000'000};  // not ascending
  EXPECT_TRUE(scan_from_lcm(m, &bad).times.empty());
  m.times = {0, 1, 2};  // nowhere near utime
  EXPECT_TRUE(scan_from_lcm(m, &bad).times.empty());
  EXPECT_EQ(bad, 2);
  m.thetas = {0, 1};  // disagrees with num_ranges
  EXPECT_TRUE(scan_from_lcm(m, &bad).ranges.empty());
}

}  // namespace
}  // namespace botlab::slam
