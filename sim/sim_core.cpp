#include "sim/sim_core.hpp"

#include <cmath>
#include <stdexcept>

#include "common/conversions.hpp"

namespace botlab::sim {

SimCore::SimCore(const SimParams& params, const LidarParams& lidar, World world, std::unique_ptr<SimulatedRobot> robot,
                 const Pose2D& lidar_mount, double footprint_radius)
    : params_(params), world_(std::move(world)), robot_(std::move(robot)),
      lidar_(lidar, lidar_mount, params.start_utime), footprint_radius_(footprint_radius),
      next_true_pose_(params.start_utime) {
  if (params.step_hz < 10 || params.step_hz > 10000) {
    throw std::invalid_argument("sim.step_hz must be in [10, 10000], got " + std::to_string(params.step_hz));
  }
  if (!(params.true_pose_hz > 0.0)) {
    throw std::invalid_argument("sim.true_pose_hz must be positive");
  }
  if (!robot_) throw std::invalid_argument("SimCore needs a robot");
}

int64_t SimCore::time_of(int64_t k) const {
  // Exact integer arithmetic: step k starts at start + floor(k * 1e6 / step_hz).
  return params_.start_utime + (k * 1000000) / params_.step_hz;
}

StepOutput SimCore::step() {
  StepOutput out;
  const int64_t t0 = now(), t1 = next_time();
  const double dt = static_cast<double>(t1 - t0) * 1e-6;
  const StampedPose before{t0, robot_->true_pose()};
  robot_->step(dt);
  StampedPose after{t1, robot_->true_pose()};
  // Walls stop the robot: the body may not enter a wall; it stays where it was (wheels spin).
  if (world_.clearance(after.pose.x, after.pose.y, footprint_radius_) < footprint_radius_ &&
      world_.clearance(after.pose.x, after.pose.y, footprint_radius_) <
          world_.clearance(before.pose.x, before.pose.y, footprint_radius_)) {
    ++collisions_;
    Pose2D held = before.pose;
    held.theta = after.pose.theta;  // turning in place is still possible
    robot_->set_true_pose(held);
    after.pose = held;
  }
  const PoseAt pose_at = [&before, &after](int64_t t) { return interpolate(before, after, t); };
  if (lidar_enabled_) out.scans = lidar_.advance(t1, pose_at, world_);
  out.from = before;
  out.to = after;
  if (t1 >= next_true_pose_) {
    out.true_pose = to_lcm(after.pose, t1);
    next_true_pose_ += static_cast<int64_t>(std::llround(1e6 / params_.true_pose_hz));
    if (next_true_pose_ <= t1) next_true_pose_ = t1 + 1;
  }
  ++step_;
  return out;
}

bool SimCore::teleport(const Pose2D& pose) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) return false;
  if (world_.clearance(pose.x, pose.y, footprint_radius_) < footprint_radius_) return false;
  robot_->set_true_pose(Pose2D{pose.x, pose.y, wrap_angle(pose.theta)});
  return true;
}


}  // namespace botlab::sim
