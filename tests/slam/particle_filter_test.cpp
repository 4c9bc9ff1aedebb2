#include <gtest/gtest.h>

#include <cmath>

#include "slam/particle_filter.hpp"

namespace botlab::slam {
namespace {

TEST(ParticleFilter, LowVarianceResamplingFollowsWeights) {
  ParticleFilterParams p;
  ParticleFilter pf(p);
  pf.initialize_at({0, 0, 0}, 1000);
  // Make a filter whose weights are 0.75 on x=1 and 0.25 on x=-1, via a two-point set.
  auto& parts = const_cast<std::vector<Particle>&>(pf.particles());
  for (size_t i = 0; i < parts.size(); ++i) {
    parts[i].pose.x = i < 500 ? 1.0 : -1.0;
    parts[i].weight = i < 500 ? 1.5 / 1000 : 0.5 / 1000;
  }
  pf.resample();
  int ones = 0;
  for (const auto& q : pf.particles()) {
    ones += q.pose.x > 0;
    EXPECT_DOUBLE_EQ(q.weight, 1.0 / 1000);
  }
  EXPECT_NEAR(ones, 750, 1);  // low variance: exact up to one
  pf.resample(10);
  EXPECT_EQ(pf.size(), 10);
}

TEST(ParticleFilter, UniformInitialisationOnlyInFreeCells) {
  OccupancyGrid g(50, 50, 0.1, 0, 0, 50);
  for (int y = 10; y < 20; ++y)
    for (int x = 30; x < 40; ++x) g(x, y) = -50;
  ParticleFilterParams p;
  ParticleFilter pf(p);
  ASSERT_TRUE(pf.initialize_uniform(g, 10000));
  for (const auto& q : pf.particles()) {
    const Cell c = g.world_to_cell(q.pose.x, q.pose.y);
    ASSERT_TRUE(g.in_bounds(c));
    ASSERT_LT(g.at(c), 0);
  }
  OccupancyGrid full(10, 10, 0.1, 0, 0, 10);
  EXPECT_FALSE(pf.initialize_uniform(full, 10));
  EXPECT_EQ(pf.size(), 10000);
}

TEST(ParticleFilter, SameSeedSameParticles) {
  OccupancyGrid g(50, 50, 0.1, 0, 0, -10);
  ParticleFilterParams p;
  ParticleFilter a(p), b(p);
  a.initialize_uniform(g, 100);
  b.initialize_uniform(g, 100);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.particles()[i].pose.x, b.particles()[i].pose.x);
  p.seed = 2;
  ParticleFilter c(p);
  c.initialize_uniform(g, 100);
  EXPECT_NE(a.particles()[0].pose.x, c.particles()[0].pose.x);
}

TEST(ParticleFilter, EstimateAndSpread) {
  ParticleFilterParams p;
  ParticleFilter pf(p);
  pf.initialize_at({1.0, 2.0, 3.1}, 100);
  pf.jitter(0.01, 0.05);
  const Pose2D e = pf.estimate();
  EXPECT_NEAR(e.x, 1.0, 0.01);
  EXPECT_NEAR(std::abs(e.theta), 3.1, 0.05);  // circular mean across the wrap
  const Spread s = pf.spread();
  EXPECT_NEAR(s.position, 0.01 * std::sqrt(2.0), 0.005);
  EXPECT_NEAR(s.heading, 0.05, 0.015);
}


TEST(ParticleFilter, DrawAroundRedrawsEveryParticleFromTheMatch) {
  ParticleFilterParams p;
  p.num_particles = 4000;
  ParticleFilter f(p);
  const Pose2D before{1.0, 2.0, 0.5}, match{1.3, 1.8, 0.6};
  f.initialize_at(before, p.num_particles);
  f.draw_around(match, 0.01, 0.02);
  double sx = 0, sy = 0, st = 0, sxx = 0, stt = 0;
  for (const Particle& q : f.particles()) {
    EXPECT_EQ(q.parent.x, before.x);  // the pose it came from
    EXPECT_DOUBLE_EQ(q.weight, 1.0 / p.num_particles);
    sx += q.pose.x;
    sy += q.pose.y;
    st += q.pose.theta;
    sxx += (q.pose.x - match.x) * (q.pose.x - match.x);
    stt += (q.pose.theta - match.theta) * (q.pose.theta - match.theta);
  }
  const double n = p.num_particles;
  EXPECT_NEAR(sx / n, match.x, 0.001);
  EXPECT_NEAR(sy / n, match.y, 0.001);
  EXPECT_NEAR(st / n, match.theta, 0.002);
  EXPECT_NEAR(std::sqrt(sxx / n), 0.01, 0.001);
  EXPECT_NEAR(std::sqrt(stt / n), 0.02, 0.002);
}

}  // namespace
}  // namespace botlab::slam
