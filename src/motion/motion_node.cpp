#include "motion/motion_node.hpp"

#include <cmath>
#include <vector>

#include "common/channels.hpp"
#include "common/conversions.hpp"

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
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) {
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
  slam_pose_ = pose;
  slam_received_ = now;
}

void MotionNode::on_odometry(const mbot_lcm_msgs::pose2D_t& pose, int64_t) { odometry_ = pose; }

void MotionNode::on_timesync(const mbot_lcm_msgs::timestamp_t&, int64_t) { synced_ = true; }

bool MotionNode::using_slam(int64_t now) const {
  return slam_pose_.has_value() &&
         static_cast<double>(now - slam_received_) <= params_.slam_pose_timeout_s * 1e6;
}

std::optional<mbot_lcm_msgs::twist2D_t> MotionNode::tick(int64_t now) {
  if (!synced_) {
    return std::nullopt;
  }
  mbot_lcm_msgs::twist2D_t cmd{};
  cmd.utime = now;
  const std::optional<mbot_lcm_msgs::pose2D_t>& pose = using_slam(now) ? slam_pose_ : odometry_;
  if (pose && controller_.has_path()) {
    const VelocityCommand v = controller_.update(from_lcm(*pose));
    cmd.vx = static_cast<float>(v.v);
    cmd.wz = static_cast<float>(v.omega);
  }
  return cmd;
}

}  // namespace botlab::motion
