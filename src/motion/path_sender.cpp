#include "motion/path_sender.hpp"

#include "motion/paths.hpp"

namespace botlab::motion {

PathSender::PathSender(std::vector<Pose2D> path, const PathSenderParams& params)
    : path_(std::move(path)), params_(params) {}

void PathSender::on_pose(const Pose2D& pose) {
  pose_ = pose;
  while (next_ < path_.size()) {
    const double tolerance = next_ + 1 == path_.size() ? params_.final_tolerance : params_.visit_radius;
    if (distance(pose, path_[next_]) > tolerance) break;
    ++next_;
  }
}

void PathSender::on_ack(int64_t creation_time) {
  if (msg_ && creation_time == msg_->utime) acked_ = true;
}

void PathSender::on_command(int64_t now_us) {
  if (lost_) {
    // Commands again after a silence: a new controller, without our path.
    lost_ = false;
    resend_remaining_ = true;
    ++restarts_;
  }
  commands_seen_ = true;
  last_command_us_ = now_us;
}

std::optional<mbot_lcm_msgs::path2D_t> PathSender::tick(int64_t now_us, int64_t utime) {
  if (done()) return std::nullopt;
  if (commands_seen_ && !lost_ && static_cast<double>(now_us - last_command_us_) > params_.controller_lost_s * 1e6) {
    lost_ = true;
  }
  if (!msg_) {
    msg_ = to_path_message(path_, utime);
  } else if (resend_remaining_) {
    resend_remaining_ = false;
    std::vector<Pose2D> rest;
    if (pose_) rest.push_back(*pose_);
    rest.insert(rest.end(), path_.begin() + static_cast<std::ptrdiff_t>(next_), path_.end());
    // A new stamp: the restarted controller must take it as a new path.
    msg_ = to_path_message(rest, utime > msg_->utime ? utime : msg_->utime + 1);
    acked_ = false;
    sent_ = false;
  }
  if (acked_) return std::nullopt;
  if (sent_ && static_cast<double>(now_us - last_send_us_) < params_.resend_period_s * 1e6) return std::nullopt;
  sent_ = true;
  last_send_us_ = now_us;
  return msg_;
}

}  // namespace botlab::motion
