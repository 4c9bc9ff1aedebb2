#include "competition/score.hpp"

#include <cmath>
#include <numbers>

namespace botlab::competition {

CircuitResult circuit_loops(const std::vector<Point2>& circuit, int loops, const std::vector<StampedPose>& trajectory,
                            double radius, double start_motion) {
  CircuitResult r;
  if (circuit.size() < 2 || loops < 1 || trajectory.empty()) return r;
  const std::vector<Point2> per_loop(circuit.begin() + 1, circuit.end());
  const Pose2D first = trajectory.front().pose;
  double loop_start = -1.0;
  size_t next = 0;  // index in per_loop of the next waypoint to pass
  for (const StampedPose& s : trajectory) {
    const double t = static_cast<double>(s.utime) * 1e-6;
    if (r.start_s < 0.0) {
      if (std::hypot(s.pose.x - first.x, s.pose.y - first.y) <= start_motion) continue;
      r.start_s = t;
      loop_start = t;
    }
    const Point2& w = per_loop[next];
    if (std::hypot(s.pose.x - w.x, s.pose.y - w.y) > radius) continue;
    ++r.waypoints_passed;
    if (++next == per_loop.size()) {
      r.loop_times_s.push_back(t - loop_start);
      r.duration_s = t - r.start_s;
      loop_start = t;
      next = 0;
      if (++r.loops_done == loops) break;
    }
  }
  r.next_waypoint = per_loop[next];
  return r;
}

HomeError home_error(const Pose2D& pose, const Pose2D& home) {
  HomeError e;
  e.distance_m = std::hypot(pose.x - home.x, pose.y - home.y);
  e.heading_deg = std::abs(angle_diff(pose.theta, home.theta)) * 180.0 / std::numbers::pi;
  return e;
}

}  // namespace botlab::competition
