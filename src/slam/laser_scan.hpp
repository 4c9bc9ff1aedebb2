#pragma once
// A lidar scan as SLAM uses it, and the moving-laser-scan correction (report §II.C.1): each ray's
// origin and heading come from the robot pose interpolated at that ray's own time between the
// previous and the current SLAM pose.
#include <cstdint>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"

namespace mbot_lcm_msgs {
class lidar_t;
}

namespace botlab::slam {

/// One scan: ranges (m), thetas (rad, lidar frame, counter-clockwise) and per-ray times (µs).
struct LaserScan {
  int64_t utime = 0;
  std::vector<float> ranges;
  std::vector<float> thetas;
  std::vector<int64_t> times;  // empty or one per ray

  /// The time the scan refers to: its last valid ray time, else utime.
  int64_t end_time() const;
  /// The first ray time, else utime.
  int64_t start_time() const;
};

/// Copies a lidar_t; a message whose arrays disagree with num_ranges yields an empty scan.
/// Ray times that are absent, non-monotonic or more than 1 s away from utime are replaced by
/// utime (no motion correction for that scan) and counted in *bad_times if given.
LaserScan scan_from_lcm(const mbot_lcm_msgs::lidar_t& msg, int64_t* bad_times = nullptr);

/// A ray ready for mapping: origin and end in world coordinates, and whether it ends on an
/// obstacle (false for rays longer than the maximum distance, which only clear space).
struct AdjustedRay {
  Point2 origin;
  Point2 end;
  bool hit = true;
};

enum class RayClass { kValid, kTooShort, kBeyondMax, kInvalid };

/// Classifies a range: 0, negative, NaN and infinity are invalid.
RayClass classify_range(float range, double min_distance, double max_distance);

/// The pose at time t on the straight interpolation from prev to cur (fraction clamped to [0, 1]).
Pose2D pose_at(const StampedPose& prev, const StampedPose& cur, int64_t t);

/// Moving-laser-scan correction: rays (every `stride`-th) in world coordinates. `lidar` is the
/// lidar frame in the robot frame. Invalid and too-short rays are dropped, rays beyond
/// max_distance are cut at max_distance with hit = false (kept only if keep_beyond_max).
void adjust_scan(const LaserScan& scan, const StampedPose& prev, const StampedPose& cur, const Pose2D& lidar,
                 double min_distance, double max_distance, bool keep_beyond_max, int stride,
                 std::vector<AdjustedRay>& out);

}  // namespace botlab::slam
