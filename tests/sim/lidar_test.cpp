#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/lidar.hpp"
#include "sim/world.hpp"

using namespace botlab;
using namespace botlab::sim;

namespace {

constexpr int64_t kT0 = 1700000000000000;

double room_range(double px, double py, double a, double h) {
  const double c = std::cos(a), s = std::sin(a);
  double t = INFINITY;
  if (c > 1e-12) t = std::min(t, (h - px) / c);
  if (c < -1e-12) t = std::min(t, (-h - px) / c);
  if (s > 1e-12) t = std::min(t, (h - py) / s);
  if (s < -1e-12) t = std::min(t, (-h - py) / s);
  return t;
}

LidarParams exact() {
  LidarParams p;
  p.range_noise_std = 0.0;
  p.range_noise_fraction = 0.0;
  p.range_resolution = 0.0;
  p.dropout_probability = 0.0;
  return p;
}

World room_grid() {
  OccupancyGrid g(100, 100, 0.05, -2.5, -2.5, -127);
  for (int i = 0; i < 100; ++i) g(9, i) = g(90, i) = g(i, 9) = g(i, 90) = 127;
  return World::from_grid(g);
}

std::vector<mbot_lcm_msgs::lidar_t> run(LidarSim& lidar, const World& w, const PoseAt& pose_at, double seconds) {
  std::vector<mbot_lcm_msgs::lidar_t> scans;
  const int64_t step = 4545;  // a 220 Hz simulation step
  for (int64_t t = kT0 + step; t <= kT0 + static_cast<int64_t>(seconds * 1e6); t += step) {
    for (auto& s : lidar.advance(t, pose_at, w)) scans.push_back(std::move(s));
  }
  return scans;
}

}  // namespace

TEST(Lidar, StaticRobotSeesRoomWallsAtComputedRanges) {
  const World vector_room = parse_world_text("box 0 0 4 4\n");
  const World grid_room = room_grid();
  for (const World* w : {&vector_room, &grid_room}) {
    LidarSim lidar(exact(), Pose2D{}, kT0);
    const Pose2D robot{0.3, -0.7, 0.4};
    const auto scans = run(lidar, *w, [&](int64_t) { return robot; }, 1.0);
    ASSERT_GE(scans.size(), 6u);
    for (const auto& s : scans) {
      // 8000 samples/s at 7 Hz, every 4th kept: 285 or 286 rays per revolution.
      EXPECT_GE(s.num_ranges, 285);
      EXPECT_LE(s.num_ranges, 286);
      ASSERT_EQ(s.ranges.size(), static_cast<size_t>(s.num_ranges));
      ASSERT_EQ(s.times.size(), s.ranges.size());
      // utime: the end of the revolution (its last sample, kept or not).
      EXPECT_GE(s.utime, s.times.back());
      EXPECT_LT(s.utime - s.times.back(), 4 * 125 + 1);
      EXPECT_NEAR(static_cast<double>(s.times.back() - s.times.front()), 1e6 / 7.0, 2000.0);
      for (int i = 0; i < s.num_ranges; ++i) {
        if (i > 0) {
          EXPECT_GT(s.thetas[i], s.thetas[i - 1]) << "thetas ascend counter-clockwise";
          EXPECT_GT(s.times[i], s.times[i - 1]);
        }
        EXPECT_GE(s.thetas[i], 0.0f);
        EXPECT_LT(s.thetas[i], 2 * std::numbers::pi);
        const double expected = room_range(robot.x, robot.y, robot.theta + s.thetas[i], 2.0);
        EXPECT_NEAR(s.ranges[i], expected, 2e-5 * expected + 1e-5) << "ray " << i;
      }
    }
  }
}

TEST(Lidar, MovingRobotCastsEachRayFromItsOwnPose) {
  const World w = parse_world_text("box 0 0 4 4\n");
  // Driving at 0.5 m/s while turning at 1 rad/s.
  auto pose_at = [](int64_t t) {
    const double dt = static_cast<double>(t - kT0) * 1e-6;
    return Pose2D{-0.5 + 0.5 * dt, 0.2, 0.1 + 1.0 * dt};
  };
  LidarSim lidar(exact(), Pose2D{}, kT0);
  const auto scans = run(lidar, w, pose_at, 1.0);
  ASSERT_GE(scans.size(), 6u);
  double worst_skew = 0.0;
  for (const auto& s : scans) {
    const Pose2D at_start = pose_at(s.times.front());
    for (int i = 0; i < s.num_ranges; ++i) {
      const Pose2D p = pose_at(s.times[i]);
      const double expected = room_range(p.x, p.y, p.theta + s.thetas[i], 2.0);
      EXPECT_NEAR(s.ranges[i], expected, 2e-5 * expected + 1e-5);
      const double unskewed = room_range(at_start.x, at_start.y, at_start.theta + s.thetas[i], 2.0);
      worst_skew = std::max(worst_skew, std::abs(expected - unskewed));
    }
  }
  // The motion within a revolution matters: ranges differ from a scan taken at one pose.
  EXPECT_GT(worst_skew, 0.1);
}

TEST(Lidar, MountOffsetIsApplied) {
  const World w = parse_world_text("box 0 0 4 4\n");
  LidarSim lidar(exact(), Pose2D{0.05, 0.0, std::numbers::pi / 2}, kT0);
  const auto scans = run(lidar, w, [](int64_t) { return Pose2D{}; }, 0.3);
  ASSERT_FALSE(scans.empty());
  const auto& s = scans.front();
  for (int i = 0; i < s.num_ranges; ++i) {
    EXPECT_NEAR(s.ranges[i], room_range(0.05, 0.0, std::numbers::pi / 2 + s.thetas[i], 2.0), 1e-4);
  }
}

TEST(Lidar, NoiseQuantisationDropoutsAndLimits) {
  const World w = parse_world_text("box 0 0 4 4\n");
  LidarParams p;  // defaults: noise, 0.25 mm steps, 1 % drop-outs
  p.dropout_probability = 0.05;
  LidarSim lidar(p, Pose2D{}, kT0);
  const Pose2D robot{0.0, 0.0, 0.0};
  const auto scans = run(lidar, w, [&](int64_t) { return robot; }, 10.0);
  int64_t total = 0, zeros = 0;
  double sum = 0.0, sum2 = 0.0;
  for (const auto& s : scans) {
    for (int i = 0; i < s.num_ranges; ++i) {
      ++total;
      if (s.ranges[i] == 0.0f) {
        ++zeros;
        EXPECT_EQ(s.intensities[i], 0.0f);
        continue;
      }
      const double q = s.ranges[i] / p.range_resolution;
      EXPECT_NEAR(q, std::round(q), 1e-2) << "ranges are quantised";
      const double expected = room_range(0, 0, s.thetas[i], 2.0);
      const double e = (s.ranges[i] - expected) / (p.range_noise_std + p.range_noise_fraction * expected);
      sum += e;
      sum2 += e * e;
    }
  }
  const double n = static_cast<double>(total - zeros);
  ASSERT_GT(n, 10000);
  EXPECT_NEAR(static_cast<double>(zeros) / total, 0.05, 0.01);
  EXPECT_NEAR(sum / n, 0.0, 0.05) << "noise is unbiased";
  EXPECT_NEAR(std::sqrt(sum2 / n), 1.0, 0.05) << "noise has the configured spread";

  // Too close and too far read 0.
  LidarSim near_lidar(exact(), Pose2D{}, kT0);
  const auto near_scans = run(near_lidar, w, [](int64_t) { return Pose2D{1.9, 0.0, 0.0}; }, 0.3);
  ASSERT_FALSE(near_scans.empty());
  EXPECT_EQ(near_scans.front().ranges.front(), 0.0f) << "wall at 0.1 m is under min_range";
  const World big = parse_world_text("box 0 0 30 30\n");
  LidarSim far_lidar(exact(), Pose2D{}, kT0);
  const auto far_scans = run(far_lidar, big, [](int64_t) { return Pose2D{}; }, 0.3);
  ASSERT_FALSE(far_scans.empty());
  for (float r : far_scans.front().ranges) EXPECT_EQ(r, 0.0f) << "walls at 15 m are beyond max_range";
}

TEST(Lidar, FullRaysRotationRateAndSeed) {
  const World w = parse_world_text("box 0 0 4 4\n");
  LidarParams p;
  p.full_rays = true;
  p.rotation_hz = 5.5;
  LidarSim full(p, Pose2D{}, kT0);
  const auto scans = run(full, w, [](int64_t) { return Pose2D{}; }, 2.0);
  ASSERT_GE(scans.size(), 10u);
  for (const auto& s : scans) {
    EXPECT_NEAR(s.num_ranges, 8000 / 5.5, 2.0);
  }
  // Same seed: identical; another seed: different noise.
  LidarSim a(LidarParams{}, Pose2D{}, kT0), b(LidarParams{}, Pose2D{}, kT0);
  LidarParams other;
  other.seed = 99;
  LidarSim c(other, Pose2D{}, kT0);
  auto fixed = [](int64_t) { return Pose2D{0.1, 0.2, 0.3}; };
  const auto sa = run(a, w, fixed, 0.5), sb = run(b, w, fixed, 0.5), sc = run(c, w, fixed, 0.5);
  ASSERT_EQ(sa.size(), sb.size());
  for (size_t i = 0; i < sa.size(); ++i) {
    EXPECT_EQ(sa[i].ranges, sb[i].ranges);
    EXPECT_EQ(sa[i].times, sb[i].times);
  }
  EXPECT_NE(sa.front().ranges, sc.front().ranges);
  EXPECT_THROW(LidarSim(LidarParams{.rotation_hz = 0.0}, Pose2D{}, kT0), std::invalid_argument);
}
