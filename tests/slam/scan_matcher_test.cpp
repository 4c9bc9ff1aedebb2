#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/raycast.hpp"
#include "slam/scan_matcher.hpp"
#include "synthetic_world.hpp"

namespace botlab::slam {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// A 360-ray scan of `world` from `pose`, as end points in the robot frame (misses dropped).
std::vector<Point2> scan_points(const OccupancyGrid& world, const Pose2D& pose, double max_range, int rays = 360) {
  std::vector<Point2> pts;
  for (int i = 0; i < rays; ++i) {
    const double a = -std::numbers::pi + 2.0 * std::numbers::pi * i / rays;
    const RayHit hit = cast_ray(world, pose.x, pose.y, pose.theta + a, max_range);
    if (!hit.hit) continue;
    pts.push_back({hit.range * std::cos(a), hit.range * std::sin(a)});
  }
  return pts;
}

/// The map SLAM would have built: the cells holding the end points of dense scans from `views`
/// (no views: the world itself).
OccupancyGrid endpoint_map(const OccupancyGrid& world, const std::vector<Pose2D>& views, double max_range) {
  OccupancyGrid map(world.width(), world.height(), world.meters_per_cell(), world.origin_x(), world.origin_y(), -100);
  for (const Pose2D& v : views) {
    for (const Point2& p : scan_points(world, v, max_range, 1440)) {
      const Pose2D e = compose(v, {p.x, p.y, 0.0});
      const Cell c = map.world_to_cell(e.x, e.y);
      if (map.in_bounds(c)) map(c.x, c.y) = 100;
    }
  }
  return map;
}

struct Fixture {
  OccupancyGrid world;
  OccupancyGrid map;
  ObstacleDistanceField field;
  Fixture(OccupancyGrid w, const std::vector<Pose2D>& views, double max_range)
      : world(std::move(w)), map(views.empty() ? world : endpoint_map(world, views, max_range)) {
    field.compute(map, 20, 10);
  }
  ScanMatcher matcher(const ScanMatcherConfig& config = {}) const {
    ScanMatcher m(config);
    m.set_field(&field, map.origin_x(), map.origin_y(), map.meters_per_cell());
    return m;
  }
};

TEST(ScanMatcher, RecoversKnownOffsetsInARoom) {
  const Pose2D truth{0.9, -1.3, 0.4};
  const Fixture f(testing::make_world(0.05), {truth, {0.5, -1.0, 0.0}}, 8.0);
  const auto pts = scan_points(f.world, truth, 8.0);
  ASSERT_GT(pts.size(), 300u);
  ScanMatcher m = f.matcher();
  const Pose2D offsets[] = {{0.2, -0.15, 5 * kDeg}, {-0.25, 0.1, -12 * kDeg}, {0.05, 0.28, 18 * kDeg}, {0, 0, 0}};
  for (const Pose2D& o : offsets) {
    const Pose2D initial{truth.x + o.x, truth.y + o.y, truth.theta + o.theta};
    const ScanMatchResult r = m.match(pts, initial);
    ASSERT_TRUE(r.found) << o.x << " " << o.y << " " << o.theta;
    EXPECT_TRUE(r.good());
    EXPECT_LT(std::hypot(r.pose.x - truth.x, r.pose.y - truth.y), 0.05) << o.x << " " << o.y;
    EXPECT_LT(std::abs(angle_diff(r.pose.theta, truth.theta)), 0.5 * kDeg) << o.theta;
    EXPECT_GT(r.score, 0.6);
    EXPECT_GE(r.score, r.initial_score);
    EXPECT_GT(r.information_ratio, 0.1);
  }
}

TEST(ScanMatcher, RefinementBeatsTheGridOnSubCellOffsets) {
  const Pose2D truth{-1.234, 0.567, -0.3};
  const Fixture f(testing::make_world(0.05), {{-1.0, 0.5, 0.0}, {-1.5, 0.7, 1.0}}, 8.0);
  const auto pts = scan_points(f.world, truth, 8.0);
  ScanMatcherConfig no_refine;
  no_refine.refine_iterations = 0;
  ScanMatcher coarse = f.matcher(no_refine), fine = f.matcher();
  const Pose2D initial{truth.x + 0.137, truth.y - 0.071, truth.theta + 2.3 * kDeg};
  const ScanMatchResult a = coarse.match(pts, initial), b = fine.match(pts, initial);
  ASSERT_TRUE(a.found);
  ASSERT_TRUE(b.found);
  EXPECT_GE(b.score, a.score);
  EXPECT_LT(std::hypot(b.pose.x - truth.x, b.pose.y - truth.y), 0.025);
}

TEST(ScanMatcher, OutsideTheWindowIsNotFound) {
  const Pose2D truth{0.9, -1.3, 0.4};
  const Fixture f(testing::make_world(0.05), {truth, {0.5, -1.0, 0.0}}, 8.0);
  const auto pts = scan_points(f.world, truth, 8.0);
  ScanMatcherConfig c;
  c.window_xy = 0.1;
  c.window_theta = 2 * kDeg;
  c.min_score = 0.6;
  ScanMatcher m = f.matcher(c);
  const ScanMatchResult r = m.match(pts, {truth.x + 0.6, truth.y, truth.theta + 25 * kDeg});
  EXPECT_FALSE(r.good());
  EXPECT_LT(r.score, 0.6);
}

TEST(ScanMatcher, FlagsAFeaturelessCorridorAlongItsAxis) {
  // 60 m x 2 m corridor, walls along x only, the lidar sees 8 m: no end, no feature.
  OccupancyGrid g(1200, 60, 0.05, -30.0, -1.5, -100);
  for (int x = 0; x < g.width(); ++x) {
    for (int y : {10, 11, 50, 51}) g(x, y) = 100;
  }
  const Pose2D truth{0.3, 0.0, 0.05};
  const Fixture f(std::move(g), {}, 8.0);  // the walls themselves: straight, no end point pattern
  const auto pts = scan_points(f.world, truth, 8.0);
  ASSERT_GT(pts.size(), 200u);
  ScanMatcher m = f.matcher();
  const ScanMatchResult r = m.match(pts, {truth.x + 0.2, truth.y + 0.08, truth.theta - 3 * kDeg});
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.degenerate);
  EXPECT_FALSE(r.good());
  EXPECT_LT(r.information_ratio, 0.02);
  // The weak direction is the corridor's axis; across it and in heading the match still holds.
  EXPECT_GT(std::abs(r.weak_x), 0.99);
  EXPECT_LT(std::abs(r.pose.y - truth.y), 0.05);
  EXPECT_LT(std::abs(angle_diff(r.pose.theta, truth.theta)), 0.5 * kDeg);
}

TEST(ScanMatcher, NoMapOrNoPointsIsNotFound) {
  ScanMatcher m({});
  EXPECT_FALSE(m.match({{1.0, 0.0}}, {}).found);
  const Fixture f(testing::make_world(0.05), {{0.0, -1.0, 0.0}}, 8.0);
  ScanMatcher m2 = f.matcher();
  EXPECT_FALSE(m2.match({}, {}).found);
  // An empty map: nothing scores.
  const Fixture empty(OccupancyGrid(100, 100, 0.05, -2.5, -2.5, -100), {{0.0, 0.0, 0.0}}, 8.0);
  ScanMatcher m3 = empty.matcher();
  const ScanMatchResult r = m3.match({{1.0, 0.0}, {0.0, 1.0}}, {});
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.score, 0.0);
}


/// A map holding the scan's end points twice: seen from `a` with every `drop_every`-th point
/// missing, and complete from `b`. Both places fit the scan; `b` fits it a little better.
struct TwoPlaces {
  OccupancyGrid map{200, 200, 0.025, -2.5, -2.5, -100};
  ObstacleDistanceField field;
  TwoPlaces(const std::vector<Point2>& pts, const Pose2D& a, const Pose2D& b, int drop_every) {
    for (size_t i = 0; i < pts.size(); ++i) {
      for (int place = 0; place < 2; ++place) {
        if (place == 0 && drop_every > 0 && i % static_cast<size_t>(drop_every) == 0) continue;
        const Pose2D e = compose(place == 0 ? a : b, {pts[i].x, pts[i].y, 0.0});
        const Cell c = map.world_to_cell(e.x, e.y);
        if (map.in_bounds(c)) map(c.x, c.y) = 100;
      }
    }
    field.compute(map, 20, 10);
  }
  ScanMatchResult match(const std::vector<Point2>& pts, const Pose2D& initial, double jump_margin) const {
    ScanMatcherConfig config;
    config.jump_margin = jump_margin;
    ScanMatcher m(config);
    m.set_field(&field, map.origin_x(), map.origin_y(), map.meters_per_cell());
    return m.match(pts, initial);
  }
};

std::vector<Point2> ring_of_points(int n) {
  // An irregular closed outline (a room with corners), so that one pose fits it best.
  std::vector<Point2> pts;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    const double r = 1.0 + 0.3 * std::cos(3.0 * a) + 0.15 * std::sin(5.0 * a);
    pts.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return pts;
}

TEST(ScanMatcherPrior, KeepsThePredictionWhenTheWindowOnlyOffersASlightlyBetterFit) {
  // A corridor or a map still growing ahead of the robot offers such near-ties: the best of the
  // window by a hair is far from the truth.
  const auto pts = ring_of_points(100);  // ~6 cm apart: a missing cell costs its point ~half its score
  const Pose2D a{0.0, 0.0, 0.0}, b{0.2, 0.0, 0.0};
  const TwoPlaces map(pts, a, b, 25);  // a misses 4 % of its cells
  const ScanMatchResult kept = map.match(pts, a, 0.05);
  ASSERT_TRUE(kept.found);
  EXPECT_LT(distance(kept.pose, a), 0.01);
  // Without the prior the window's best wins.
  const ScanMatchResult jumped = map.match(pts, a, 0.0);
  ASSERT_TRUE(jumped.found);
  EXPECT_LT(distance(jumped.pose, b), 0.01);
  EXPECT_GT(jumped.score, kept.score);
}

TEST(ScanMatcherPrior, JumpsWhenTheWindowsBestIsClearlyBetter) {
  // A wheel slip or a collision: odometry is off by 20 cm and the scan fits there much worse.
  const auto pts = ring_of_points(100);
  const Pose2D a{0.0, 0.0, 0.0}, b{0.2, 0.0, 0.0};
  const TwoPlaces map(pts, a, b, 3);  // a misses a third of its cells
  const ScanMatchResult r = map.match(pts, a, 0.05);
  ASSERT_TRUE(r.found);
  EXPECT_LT(distance(r.pose, b), 0.01);
  EXPECT_GT(r.score, r.initial_score + 0.05);
}

}  // namespace
}  // namespace botlab::slam
