#pragma once
// Plausible ranges for what the processes receive: a pose (odometry, SLAM_POSE, a path's
// waypoint, a goal) far outside any room the robot can be in, or a speed far beyond what an MBot
// Classic can do, is a corrupt or hostile message. Receivers reject and count it instead of
// driving toward it, mapping with it or echoing it. Non-finite values are never plausible.
#include <cmath>

namespace botlab {

struct PlausibleLimits {
  double max_position = 1e4;   // m, |x| and |y| of any pose
  double max_speed = 5.0;      // m/s, |vx| and |vy| (the MBot Classic tops out near 1 m/s)
  double max_turn_rate = 30.0;  // rad/s, |wz|

  template <class V>
  void visit(V& v) {
    v("max_position", max_position, "poses with |x| or |y| beyond this are rejected as implausible (m)");
    v("max_speed", max_speed, "velocities beyond this are rejected as implausible (m/s)");
    v("max_turn_rate", max_turn_rate, "turn rates beyond this are rejected as implausible (rad/s)");
  }

  bool position(double x, double y) const {
    return std::isfinite(x) && std::isfinite(y) && std::abs(x) <= max_position && std::abs(y) <= max_position;
  }
  /// Position plausible and a finite heading.
  bool pose(double x, double y, double theta) const { return position(x, y) && std::isfinite(theta); }
  bool velocity(double vx, double vy, double wz) const {
    return std::isfinite(vx) && std::isfinite(vy) && std::isfinite(wz) && std::abs(vx) <= max_speed &&
           std::abs(vy) <= max_speed && std::abs(wz) <= max_turn_rate;
  }
};

}  // namespace botlab
