#pragma once
// Synthetic test data for SLAM: a known grid world, a known closed trajectory, lidar scans cast
// with botlab::cast_ray from the pose at each ray's own time (as a moving RPLidar sees), and
// odometry with a scale bias, a heading drift and random noise.
#include <cstdint>
#include <vector>

#include <mbot_lcm_msgs/lidar_t.hpp>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"
#include "slam/laser_scan.hpp"
#include "slam/slam_params.hpp"
#include "slam/slam_system.hpp"

namespace botlab::slam::testing {

/// 8 m x 8 m room at 0.05 m, outer walls, a box inside the loop and four outside.
OccupancyGrid make_world(double meters_per_cell = 0.05);
/// SLAM parameters whose map covers make_world's room at meters_per_cell, with `particles`.
SlamParams world_slam_params(double meters_per_cell, int particles);

/// A stadium loop (two 3 m straights, two half circles of radius 1 m) driven at `speed`.
Pose2D trajectory_pose(double t, double speed = 0.3);

struct SyntheticLog {
  std::vector<LaserScan> scans;
  std::vector<StampedPose> odometry;  // 50 Hz
  std::vector<StampedPose> truth;     // 50 Hz
};

struct SyntheticOptions {
  double duration = 20.0;  // s
  double still_time = 2.0;  // s standing still at the start (as a robot does before it drives)
  double speed = 0.3;      // m/s
  double scan_rate = 7.0;  // Hz
  int rays = 360;
  double range_noise = 0.01;  // m
  double odom_scale_error = 0.03;   // odometry reads 3 % long
  double odom_heading_drift = 0.03;  // rad per metre travelled
  double odom_noise = 0.002;         // random per-step noise (m, rad)
  uint64_t seed = 7;
  int64_t start_utime = 1'700'000'000'000'000;
};

SyntheticLog make_log(const OccupancyGrid& world, const SyntheticOptions& options);

/// Truth at time t (linear interpolation of the 50 Hz truth).
Pose2D truth_at(const SyntheticLog& log, int64_t t);

/// Feeds `slam` the scans of `log` that end in [from_us, to_us), each after the odometry up to
/// 20 ms past its end, as a live process receives them. `odometry`: the index of the next
/// odometry message, kept between calls. Returns how many scans produced a pose.
int feed(SlamSystem& slam, const SyntheticLog& log, int64_t from_us, int64_t to_us, size_t& odometry);

/// The scan as the LIDAR message that carries it, its stamps moved by `shift` µs.
mbot_lcm_msgs::lidar_t to_lidar(const LaserScan& scan, int64_t shift = 0);

/// No cell of the map is known.
bool blank(const OccupancyGrid& map);

}  // namespace botlab::slam::testing
