#include <gtest/gtest.h>

#include <cmath>

#include "slam/evaluation.hpp"
#include "common/grid_crop.hpp"
#include "slam/particle_filter.hpp"

namespace botlab::slam {
namespace {

std::vector<StampedPose> line(double offset_y, double heading_error = 0.0) {
  std::vector<StampedPose> out;
  for (int i = 0; i <= 100; ++i) out.push_back({i * 100'000, {i * 0.01, offset_y, heading_error}});
  return out;
}

TEST(Evaluation, PoseErrorInterpolatesTheReference) {
  const auto ref = line(0.0);
  std::vector<StampedPose> est;
  for (int i = 0; i < 50; ++i) est.push_back({i * 200'000 + 50'000, {i * 0.02 + 0.005, 0.03, 0.1}});
  est.push_back({20'000'000, {0, 0, 0}});  // outside the reference
  const auto e = pose_error(est, ref);
  EXPECT_EQ(e.translation.count, 50);
  EXPECT_EQ(e.unmatched, 1);
  EXPECT_NEAR(e.translation.rms, 0.03, 1e-9);
  EXPECT_NEAR(e.translation.max, 0.03, 1e-9);
  EXPECT_NEAR(e.rotation.mean, 0.1, 1e-9);
}

TEST(Evaluation, AlignFirstPoseRemovesAFrameOffset) {
  const auto ref = line(0.0);
  std::vector<StampedPose> est;
  const Pose2D frame{1.0, -2.0, 0.7};
  for (const auto& p : ref) est.push_back({p.utime, compose(frame, p.pose)});
  EXPECT_GT(pose_error(est, ref).translation.rms, 1.0);
  EXPECT_NEAR(pose_error(align_first_pose(est, ref), ref).translation.rms, 0.0, 1e-9);
}

TEST(Evaluation, AlignLeastSquaresFitsTheWholeTrajectory) {
  // An L-shaped reference; the estimate is it in another frame, with its first pose off by 0.2 m.
  std::vector<StampedPose> ref;
  for (int i = 0; i <= 40; ++i) ref.push_back({i * 100'000, {i < 20 ? i * 0.1 : 2.0, i < 20 ? 0.0 : (i - 20) * 0.1, 0.0}});
  const Pose2D frame{1.0, -2.0, 0.7};
  std::vector<StampedPose> est;
  for (const auto& p : ref) est.push_back({p.utime, compose(frame, p.pose)});
  EXPECT_NEAR(pose_error(align_least_squares(est, ref), ref).translation.rms, 0.0, 1e-9);
  est.front().pose.x += 0.2;
  // One bad pose: the least-squares fit spreads it, aligning on it would shift everything.
  const double ls = pose_error(align_least_squares(est, ref), ref).translation.rms;
  const double first = pose_error(align_first_pose(est, ref), ref).translation.rms;
  EXPECT_LT(ls, 0.2 / std::sqrt(41.0) + 1e-3);
  EXPECT_LT(ls, first);
}

TEST(Evaluation, RelationErrorAndParsing) {
  int bad = 0;
  const auto rel = parse_relations("0.1 0.5 0.04 0 0 0 0 0\n# c\nbroken line\n0.1 0.9 0.08 0.0 0 0 0 0.1\n", &bad);
  ASSERT_EQ(rel.size(), 2u);
  EXPECT_EQ(bad, 1);
  const auto est = line(0.0);  // t in 0.1 s steps, x = t / 10
  const auto r = relation_error(est, rel);
  EXPECT_EQ(r.used, 2);
  EXPECT_NEAR(r.translation.max, 0.0, 1e-9);
  EXPECT_NEAR(r.rotation.max, 0.1, 1e-9);
  const auto missing = relation_error(est, {{0.1234, 0.5, {}}});
  EXPECT_EQ(missing.skipped, 1);
}

TEST(Evaluation, MapQualityPrecisionRecallWithOneCellTolerance) {
  OccupancyGrid truth(40, 40, 0.05, 0, 0, -100);
  for (int y = 5; y < 35; ++y) truth(20, y) = 100;
  OccupancyGrid est(40, 40, 0.05, 0, 0, 0);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 20; ++x) est(x, y) = -10;  // observed the left side only
  for (int y = 5; y < 35; ++y) est(19, y) = 50;  // the wall, one cell off
  est(5, 5) = 50;                               // a false obstacle
  const MapQuality q = map_quality(est, truth);
  EXPECT_EQ(q.estimated_occupied, 31);
  EXPECT_NEAR(q.precision, 30.0 / 31.0, 1e-9);
  EXPECT_NEAR(q.recall, 1.0, 1e-9);
  EXPECT_NEAR(q.free_agreement, 769.0 / 800.0, 1e-9);  // the 31 estimated obstacles lie on true free cells
}

TEST(Evaluation, TumRoundTrip) {
  const std::vector<StampedPose> t{{1'700'000'000'123'456, {1.5, -2.25, 3.0}}, {1'700'000'000'223'456, {1.6, -2.0, -3.1}}};
  int bad = 0;
  const auto back = parse_tum(to_tum(t) + "garbage\n", &bad);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(bad, 1);
  EXPECT_EQ(back[0].utime, t[0].utime);
  EXPECT_NEAR(back[1].pose.theta, -3.1, 1e-6);
  EXPECT_NEAR(back[0].pose.y, -2.25, 1e-6);
}

TEST(GridCrop, KeepsTheObservedPartInTheSameFrame) {
  OccupancyGrid g(100, 80, 0.1, -5, -4, 0);
  g(30, 20) = 5;
  g(40, 50) = -5;
  const OccupancyGrid c = crop_to_observed(g, 2);
  EXPECT_EQ(c.width(), 15);
  EXPECT_EQ(c.height(), 35);
  const Cell a = c.world_to_cell(g.cell_center(30, 20).x, g.cell_center(30, 20).y);
  EXPECT_EQ(c.at(a), 5);
}

TEST(ParticleFilterQuality, LowWhenLostAndReinvigorationDrawsFreeSpace) {
  OccupancyGrid map(100, 100, 0.05, 0, 0, -100);
  for (int y = 0; y < 100; ++y) map(70, y) = 100;
  SensorModelParams sp;
  MappingParams mp;
  mp.meters_per_cell = 0.05;
  SensorModel sensor(sp, mp);
  sensor.set_map(map);
  LaserScan scan;
  for (int i = -10; i <= 10; ++i) {
    scan.ranges.push_back(static_cast<float>(1.5 / std::cos(i * 0.05)));
    scan.thetas.push_back(static_cast<float>(i * 0.05));
  }
  sensor.prepare_scan(scan, {0, {}}, {0, {}});
  ParticleFilterParams fp;
  ParticleFilter good(fp), lost(fp);
  good.initialize_at({2.0, 2.5, 0.0}, 100);
  lost.initialize_at({0.5, 2.5, 0.0}, 100);
  EXPECT_GT(good.quality(sensor), 0.9);
  EXPECT_LT(lost.quality(sensor), fp.quality_threshold);
  EXPECT_EQ(lost.reinvigorate(map, 0.25), 25);
  int moved = 0;
  for (const auto& p : lost.particles()) {
    ASSERT_LT(map.at(map.world_to_cell(p.pose.x, p.pose.y)), 0);
    moved += std::abs(p.pose.x - 0.5) > 1e-9;
  }
  EXPECT_GE(moved, 24);
}

TEST(ParticleFilterWeights, AccumulateKeepsThePriorWeights) {
  OccupancyGrid map(50, 50, 0.05, 0, 0, -100);
  SensorModelParams sp;
  MappingParams mp;
  SensorModel sensor(sp, mp);
  sensor.set_map(map);  // no obstacle: every particle gets the same likelihood
  LaserScan scan{0, {1.0f}, {0.0f}, {}};
  sensor.prepare_scan(scan, {0, {}}, {0, {}});
  ParticleFilterParams fp;
  ParticleFilter pf(fp);
  pf.initialize_at({1, 1, 0}, 4);
  auto& parts = const_cast<std::vector<Particle>&>(pf.particles());
  parts[0].weight = 0.7;
  parts[1].weight = parts[2].weight = parts[3].weight = 0.1;
  pf.weight(sensor, 1.0, true);
  EXPECT_NEAR(pf.particles()[0].weight, 0.7, 1e-12);
  EXPECT_NEAR(pf.effective_sample_size(), 1.0 / (0.49 + 0.03), 1e-9);
  pf.weight(sensor, 1.0, false);
  EXPECT_NEAR(pf.particles()[0].weight, 0.25, 1e-12);
}

}  // namespace
}  // namespace botlab::slam
