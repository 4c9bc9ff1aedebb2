#include "synthetic_world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/random.hpp"
#include "common/raycast.hpp"

namespace botlab::slam::testing {

namespace {
void fill_box(OccupancyGrid& g, double x0, double y0, double x1, double y1) {
  const Cell a = g.world_to_cell(x0, y0), b = g.world_to_cell(x1, y1);
  for (int y = a.y; y <= b.y; ++y) {
    for (int x = a.x; x <= b.x; ++x) {
      if (g.in_bounds(x, y)) g(x, y) = 100;
    }
  }
}
}  // namespace

SlamParams world_slam_params(double meters_per_cell, int particles) {
  SlamParams p;
  p.mapping.width_m = 8.0;
  p.mapping.height_m = 8.0;
  p.mapping.meters_per_cell = meters_per_cell;
  p.mapping.origin_x = -4.0;
  p.mapping.origin_y = -4.0;
  p.filter.num_particles = particles;
  return p;
}

OccupancyGrid make_world(double mpc) {
  const int n = static_cast<int>(std::lround(8.0 / mpc));
  OccupancyGrid g(n, n, mpc, -4.0, -4.0, -100);
  fill_box(g, -4.0, -4.0, 4.0, -3.8);
  fill_box(g, -4.0, 3.8, 4.0, 4.0);
  fill_box(g, -4.0, -4.0, -3.8, 4.0);
  fill_box(g, 3.8, -4.0, 4.0, 4.0);
  fill_box(g, -0.4, -0.2, 0.4, 0.2);
  fill_box(g, 2.6, 2.0, 3.2, 2.8);
  fill_box(g, -3.2, -2.8, -2.6, -2.0);
  fill_box(g, -0.5, 2.6, 0.3, 3.1);
  fill_box(g, -3.3, 1.8, -2.9, 2.6);
  fill_box(g, 1.0, -3.0, 1.3, -2.2);
  return g;
}

Pose2D trajectory_pose(double t, double speed) {
  constexpr double kStraight = 3.0, kRadius = 1.0;
  const double half = std::numbers::pi * kRadius;
  const double loop = 2 * kStraight + 2 * half;
  double s = std::fmod(speed * t, loop);
  if (s < 0) s += loop;
  if (s < kStraight) return {-1.5 + s, -1.0, 0.0};
  s -= kStraight;
  if (s < half) {
    const double a = s / kRadius - std::numbers::pi / 2;
    return {1.5 + kRadius * std::cos(a), kRadius * std::sin(a), wrap_angle(a + std::numbers::pi / 2)};
  }
  s -= half;
  if (s < kStraight) return {1.5 - s, 1.0, std::numbers::pi};
  s -= kStraight;
  const double a = s / kRadius + std::numbers::pi / 2;
  return {-1.5 + kRadius * std::cos(a), kRadius * std::sin(a), wrap_angle(a + std::numbers::pi / 2)};
}

SyntheticLog make_log(const OccupancyGrid& world, const SyntheticOptions& o) {
  SyntheticLog log;
  Rng rng(o.seed);
  const int64_t dt_odom = 20'000;
  const int64_t total = static_cast<int64_t>(o.duration * 1e6);
  Pose2D odom{};
  Pose2D prev_truth = trajectory_pose(0.0, o.speed);
  for (int64_t t = 0; t <= total; t += dt_odom) {
    const Pose2D truth = trajectory_pose(std::max(0.0, t * 1e-6 - o.still_time), o.speed);
    if (t > 0) {
      const Pose2D rel = relative(prev_truth, truth);
      const double dist = std::hypot(rel.x, rel.y);
      Pose2D noisy = rel;
      noisy.x = rel.x * (1.0 + o.odom_scale_error) + o.odom_noise * dist * rng.normal();
      noisy.y = rel.y * (1.0 + o.odom_scale_error);
      noisy.theta = rel.theta + o.odom_heading_drift * dist + o.odom_noise * dist * rng.normal();
      odom = compose(odom, noisy);
    }
    prev_truth = truth;
    log.truth.push_back({o.start_utime + t, truth});
    log.odometry.push_back({o.start_utime + t, odom});
  }
  const int64_t scan_period = static_cast<int64_t>(1e6 / o.scan_rate);
  for (int64_t t0 = 0; t0 + scan_period <= total; t0 += scan_period) {
    LaserScan scan;
    for (int i = 0; i < o.rays; ++i) {
      const int64_t ti = t0 + (scan_period * i) / o.rays;
      const double theta = -std::numbers::pi + 2.0 * std::numbers::pi * i / o.rays;
      const Pose2D p = trajectory_pose(std::max(0.0, ti * 1e-6 - o.still_time), o.speed);
      const RayHit hit = cast_ray(world, p.x, p.y, p.theta + theta, 12.0);
      float range = hit.hit ? static_cast<float>(hit.range + o.range_noise * rng.normal()) : 0.0f;
      scan.ranges.push_back(range);
      scan.thetas.push_back(static_cast<float>(theta));
      scan.times.push_back(o.start_utime + ti);
    }
    scan.utime = scan.times.back();
    log.scans.push_back(std::move(scan));
  }
  return log;
}

Pose2D truth_at(const SyntheticLog& log, int64_t t) {
  for (size_t i = 1; i < log.truth.size(); ++i) {
    if (log.truth[i].utime >= t) return interpolate(log.truth[i - 1], log.truth[i], t);
  }
  return log.truth.back().pose;
}

int feed(SlamSystem& slam, const SyntheticLog& log, int64_t from_us, int64_t to_us, size_t& odometry) {
  int poses = 0;
  for (const LaserScan& scan : log.scans) {
    if (scan.end_time() < from_us || scan.end_time() >= to_us) continue;
    while (odometry < log.odometry.size() && log.odometry[odometry].utime <= scan.end_time() + 20000) {
      slam.add_odometry(log.odometry[odometry++]);
    }
    poses += slam.process_scan(scan) ? 1 : 0;
  }
  return poses;
}

bool blank(const OccupancyGrid& map) {
  return std::all_of(map.cells().begin(), map.cells().end(), [](int8_t c) { return c == 0; });
}

mbot_lcm_msgs::lidar_t to_lidar(const LaserScan& s, int64_t shift) {
  mbot_lcm_msgs::lidar_t m;
  m.utime = s.utime + shift;
  m.num_ranges = static_cast<int32_t>(s.ranges.size());
  m.ranges = s.ranges;
  m.thetas = s.thetas;
  for (int64_t t : s.times) m.times.push_back(t + shift);
  m.intensities.assign(s.ranges.size(), 0.0f);
  return m;
}

}  // namespace botlab::slam::testing
