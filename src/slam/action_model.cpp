#include "slam/action_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace botlab::slam {

MotionDelta decompose_motion(const Pose2D& a, const Pose2D& b) {
  MotionDelta d;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double dtheta = angle_diff(b.theta, a.theta);
  d.trans = std::hypot(dx, dy);
  if (d.trans < 1e-9) {
    d.trans = 0.0;
    d.rot1 = 0.0;
    d.rot2 = dtheta;
    return d;
  }
  d.rot1 = angle_diff(std::atan2(dy, dx), a.theta);
  // Backwards: travelling against the heading. Measure rot1 from the reversed direction.
  if (std::abs(d.rot1) > std::numbers::pi / 2.0) {
    d.rot1 = wrap_angle(d.rot1 + std::numbers::pi);
    d.trans = -d.trans;
  }
  d.rot2 = wrap_angle(dtheta - d.rot1);
  return d;
}

Pose2D apply_motion(const Pose2D& pose, const MotionDelta& d) {
  const double heading = pose.theta + d.rot1;
  return {pose.x + d.trans * std::cos(heading), pose.y + d.trans * std::sin(heading),
          wrap_angle(pose.theta + d.rot1 + d.rot2)};
}

ActionModel::ActionModel(const ActionModelParams& params) : params_(params) {}

void ActionModel::reset() {
  initialised_ = false;
  delta_ = {};
}

bool ActionModel::update_odometry(const Pose2D& odometry) {
  if (!std::isfinite(odometry.x) || !std::isfinite(odometry.y) || !std::isfinite(odometry.theta)) {
    return false;
  }
  if (!initialised_) {
    initialised_ = true;
    last_ = odometry;
    delta_ = {};
    return false;
  }
  const MotionDelta d = decompose_motion(last_, odometry);
  const double total_rotation = std::abs(angle_diff(odometry.theta, last_.theta));
  if (std::abs(d.trans) < params_.min_dist && total_rotation < params_.min_theta) {
    return false;
  }
  delta_ = d;
  sigma_rot1_ = std::max(params_.min_sigma_rot, params_.k1 * std::abs(d.rot1));
  sigma_trans_ = std::max(params_.min_sigma_trans, params_.k2 * std::abs(d.trans));
  sigma_rot2_ = std::max(params_.min_sigma_rot, params_.k1 * std::abs(d.rot2));
  last_ = odometry;
  return true;
}

}  // namespace botlab::slam
