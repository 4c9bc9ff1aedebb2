#pragma once
// The report's carrot-following controller (II.B, eqs. 13-20) as a plain class. The robot
// follows a path of poses: the carrot is the point `lookahead` further along the path than the
// robot's progress (its projection on the path, which only moves forward; the path's end once
// that is closer), d_fwd and θ_c are the distance and bearing to it
// (eqs. 16-17), α = θ_c - θ and β = θ_t - (α + θ) (eq. 18), v = min(max_speed, kp·d_fwd)
// (eq. 19, the report's "max" read as the saturation it describes) and ω = kα·α + kβ·β (eq. 20).
// While |α| exceeds turn_in_place_angle the forward speed is zero. The target (the path's last
// pose) is reached when within position_tolerance; the robot then turns in place to the target
// heading until within heading_tolerance and reports the path done.
#include <cstddef>
#include <vector>

#include "common/pose2d.hpp"

namespace botlab::motion {

struct CarrotParams {
  double lookahead = 0.25;            // m
  double max_speed = 0.4;             // m/s
  double max_angular_speed = 3.0;     // rad/s
  double kp = 4.0;                    // v gain on d_fwd (1/s)
  double k_alpha = 5.5;               // ω gain on α (1/s)
  double k_beta = 0.0;                // ω gain on β (1/s)
  double turn_in_place_angle_deg = 60.0;
  double position_tolerance = 0.03;   // m
  double heading_tolerance_deg = 5.0;
  bool align_final_heading = true;    // turn to the last pose's heading at the end

  template <class V>
  void visit(V& v) {
    v("lookahead", lookahead, "carrot distance ahead on the path (m)");
    v("max_speed", max_speed, "forward speed saturation (m/s)");
    v("max_angular_speed", max_angular_speed, "turn rate saturation (rad/s)");
    v("kp", kp, "forward speed gain on the carrot distance (1/s)");
    v("k_alpha", k_alpha, "turn rate gain on the bearing error alpha (1/s)");
    v("k_beta", k_beta, "turn rate gain on the heading error beta (1/s)");
    v("turn_in_place_angle_deg", turn_in_place_angle_deg, "no forward motion while |alpha| exceeds this (deg)");
    v("position_tolerance", position_tolerance, "target reached within this distance (m)");
    v("heading_tolerance_deg", heading_tolerance_deg, "final heading reached within this (deg)");
    v("align_final_heading", align_final_heading, "turn to the final pose's heading at the end");
  }
};

struct VelocityCommand {
  double v = 0.0;      // m/s
  double omega = 0.0;  // rad/s
};

class CarrotController {
 public:
  explicit CarrotController(const CarrotParams& params = {});

  /// Starts following `path` (path[0] is where the robot is). An empty path stops the robot.
  void set_path(std::vector<Pose2D> path);
  /// Drops the path (stop).
  void clear();

  /// The command for the robot at `pose`. Zero when there is no path or the target is reached.
  VelocityCommand update(const Pose2D& pose);

  bool has_path() const { return !path_.empty(); }
  /// True once the last path's target has been reached (position and heading).
  bool done() const { return done_; }
  /// The carrot of the last update (for plots and tests).
  Pose2D carrot() const { return carrot_; }
  /// Index of the path segment the robot has progressed to, and the arc length so far.
  size_t segment() const { return segment_; }
  double progress() const { return progress_; }
  double path_length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  const CarrotParams& params() const { return params_; }

 private:
  CarrotParams params_;
  Pose2D point_at(double s) const;
  std::vector<Pose2D> path_;
  std::vector<double> cumulative_;  // arc length at each path pose
  double progress_ = 0.0;           // arc length of the robot's projection
  size_t segment_ = 0;   // the robot is on segment [segment_, segment_ + 1]
  bool done_ = false;
  bool aligning_ = false;
  Pose2D carrot_;
};

}  // namespace botlab::motion
