#include "motion/motion_node.hpp"

#include <cmath>
#include <vector>

#include "common/channels.hpp"
#include "common/conversions.hpp"
#include "common/time.hpp"

namespace botlab::motion {

MotionNode::MotionNode(const MotionNodeParams& params) : params_(params), controller_(params.carrot) {}

std::optional<mbot_lcm_msgs::mbot_message_received_t> MotionNode::on_path(const mbot_lcm_msgs::path2D_t& path,
                                                                          int64_t now) {
  if (path.path_length != static_cast<int32_t>(path.path.size())) {
    ++rejected_paths_;
    return std::nullopt;
  }
  std::vector<Pose2D> poses;
  poses.reserve(path.path.size());
  for (const auto& p : path.path) {
    if (!params_.plausible.pose(p.x, p.y, p.theta)) {
      ++rejected_paths_;
      return std::nullopt;
    }
    poses.push_back(from_lcm(p));
  }
  // The same path sent again (a publisher retrying until acknowledged) does not restart it.
  const bool same = path.utime == current_path_utime_ && path.path_length == current_path_length_;
  if (!same) {
    if (poses.empty()) {
      controller_.clear();
    } else {
      controller_.set_path(std::move(poses));
    }
    current_path_utime_ = path.utime;
    current_path_length_ = path.path_length;
    ++paths_accepted_;
  }
  if (!synced_) {
    return std::nullopt;
  }
  mbot_lcm_msgs::mbot_message_received_t ack;
  ack.utime = now;
  ack.creation_time = path.utime;
  ack.channel = channels::kControllerPath;
  return ack;
}

void MotionNode::on_slam_pose(const mbot_lcm_msgs::pose2D_t& pose, int64_t now) {
  if (!params_.plausible.pose(pose.x, pose.y, pose.theta)) {
    ++rejected_poses_;
    return;
  }
  slam_pose_ = pose;
  slam_received_ = now;
}

void MotionNode::on_odometry(const mbot_lcm_msgs::pose2D_t& pose, int64_t) {
  if (!params_.plausible.pose(pose.x, pose.y, pose.theta)) {
    ++rejected_poses_;
    return;
  }
  odometry_ = pose;
  if (pose.utime <= odometry_history_.newest()) {
    odometry_history_.clear();  // the odometry clock went back (reset, new timesync): start over
    ++odometry_clock_resets_;
  }
  odometry_history_.add(stamped(pose));
}

std::optional<Pose2D> MotionNode::current_pose(int64_t now) const {
  if (!using_slam(now)) {
    if (odometry_) return from_lcm(*odometry_);
    return std::nullopt;
  }
  const Pose2D slam = from_lcm(*slam_pose_);
  const int64_t t = slam_pose_->utime;
  const auto odom_then = odometry_history_.size() < 2 ? std::nullopt : odometry_history_.between(t);
  if (!odom_then) return slam;
  return compose(slam, relative(*odom_then, odometry_history_.back().pose));
}

void MotionNode::on_timesync(const mbot_lcm_msgs::timestamp_t&, int64_t) { synced_ = true; }

bool MotionNode::using_slam(int64_t now) const {
  return slam_pose_.has_value() &&
         span_us(slam_received_, now) <= params_.slam_pose_timeout_s * 1e6;
}

std::optional<mbot_lcm_msgs::twist2D_t> MotionNode::tick(int64_t now) {
  if (!synced_) {
    return std::nullopt;
  }
  mbot_lcm_msgs::twist2D_t cmd{};
  cmd.utime = now;
  const std::optional<Pose2D> pose = current_pose(now);
  if (pose && controller_.has_path()) {
    const VelocityCommand v = controller_.update(*pose);
    cmd.vx = static_cast<float>(v.v);
    cmd.wz = static_cast<float>(v.omega);
  }
  return cmd;
}

}  // namespace botlab::motion
