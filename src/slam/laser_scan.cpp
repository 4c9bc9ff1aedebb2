#include "slam/laser_scan.hpp"

#include <mbot_lcm_msgs/lidar_t.hpp>

#include <algorithm>
#include <cmath>

#include "common/time.hpp"

namespace botlab::slam {

int64_t LaserScan::end_time() const { return times.empty() ? utime : times.back(); }
int64_t LaserScan::start_time() const { return times.empty() ? utime : times.front(); }

LaserScan scan_from_lcm(const mbot_lcm_msgs::lidar_t& msg, int64_t* bad_times) {
  LaserScan scan;
  scan.utime = msg.utime;
  const auto n = static_cast<size_t>(std::max(0, msg.num_ranges));
  if (msg.ranges.size() != n || msg.thetas.size() != n) {
    return scan;
  }
  scan.ranges = msg.ranges;
  scan.thetas = msg.thetas;
  bool times_ok = msg.times.size() == n && n > 0;
  constexpr int64_t kMaxOffset = 1'000'000;
  for (size_t i = 0; times_ok && i < n; ++i) {
    if (std::abs(span_us(msg.utime, msg.times[i])) > static_cast<double>(kMaxOffset) || (i > 0 && msg.times[i] < msg.times[i - 1])) {
      times_ok = false;
    }
  }
  if (times_ok) {
    scan.times = msg.times;
  } else if (bad_times != nullptr && n > 0) {
    ++*bad_times;
  }
  return scan;
}

RayClass classify_range(float range, double min_distance, double max_distance) {
  if (!std::isfinite(range) || !(range > 0.0f)) return RayClass::kInvalid;
  if (range < min_distance) return RayClass::kTooShort;
  if (range > max_distance) return RayClass::kBeyondMax;
  return RayClass::kValid;
}

Pose2D pose_at(const StampedPose& prev, const StampedPose& cur, int64_t t) {
  if (cur.utime <= prev.utime) return cur.pose;
  const int64_t clamped = std::clamp(t, prev.utime, cur.utime);
  return interpolate(prev, cur, clamped);
}

void adjust_scan(const LaserScan& scan, const StampedPose& prev, const StampedPose& cur, const Pose2D& lidar,
                 double min_distance, double max_distance, bool keep_beyond_max, int stride,
                 std::vector<AdjustedRay>& out) {
  out.clear();
  const size_t n = std::min(scan.ranges.size(), scan.thetas.size());
  const bool timed = scan.times.size() == n;
  stride = std::max(1, stride);
  for (size_t i = 0; i < n; i += static_cast<size_t>(stride)) {
    const RayClass cls = classify_range(scan.ranges[i], min_distance, max_distance);
    if (cls == RayClass::kInvalid || cls == RayClass::kTooShort) continue;
    if (cls == RayClass::kBeyondMax && !keep_beyond_max) continue;
    if (!std::isfinite(scan.thetas[i])) continue;
    const Pose2D robot = timed ? pose_at(prev, cur, scan.times[i]) : cur.pose;
    const Pose2D sensor = compose(robot, lidar);
    const double range = cls == RayClass::kBeyondMax ? max_distance : static_cast<double>(scan.ranges[i]);
    const double heading = sensor.theta + static_cast<double>(scan.thetas[i]);
    AdjustedRay ray;
    ray.origin = {sensor.x, sensor.y};
    ray.end = {sensor.x + range * std::cos(heading), sensor.y + range * std::sin(heading)};
    ray.hit = cls == RayClass::kValid;
    out.push_back(ray);
  }
}

}  // namespace botlab::slam
