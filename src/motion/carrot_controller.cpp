#include "motion/carrot_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace botlab::motion {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
// Projections within this distance of the best count as ties; the one furthest along wins, so
// a path that doubles back on itself (a dead end) is followed around the turn.
constexpr double kTieDistance = 0.01;
// Progress may jump at most this far beyond the carrot per update.
constexpr double kWindowSlack = 0.05;
}  // namespace

CarrotController::CarrotController(const CarrotParams& params) : params_(params) {}

void CarrotController::clear() {
  path_.clear();
  cumulative_.clear();
  progress_ = 0.0;
  segment_ = 0;
  done_ = false;
  aligning_ = false;
}

void CarrotController::set_path(std::vector<Pose2D> path) {
  clear();
  path_ = std::move(path);
  cumulative_.assign(path_.size(), 0.0);
  for (size_t i = 1; i < path_.size(); ++i) {
    cumulative_[i] = cumulative_[i - 1] + distance(path_[i - 1], path_[i]);
  }
}

Pose2D CarrotController::point_at(double s) const {
  if (path_.size() == 1 || s <= 0.0) return path_.front();
  if (s >= cumulative_.back()) return path_.back();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const size_t j = static_cast<size_t>(it - cumulative_.begin());  // cumulative_[j-1] <= s < cumulative_[j]
  const double len = cumulative_[j] - cumulative_[j - 1];
  const double t = len > 0.0 ? (s - cumulative_[j - 1]) / len : 0.0;
  const Pose2D& a = path_[j - 1];
  const Pose2D& b = path_[j];
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), b.theta};
}

VelocityCommand CarrotController::update(const Pose2D& pose) {
  if (path_.empty() || done_ || !std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) {
    return {};
  }
  const Pose2D& target = path_.back();
  const double total = cumulative_.back();
  const double turn_limit = params_.turn_in_place_angle_deg * kDegToRad;
  auto clamp_omega = [this](double w) {
    return std::clamp(w, -params_.max_angular_speed, params_.max_angular_speed);
  };

  // Progress: the robot's projection on the part of the path within reach of the carrot.
  // The window reaches the carrot, or the robot if it is further away (it may start ahead of
  // the path's first pose), but never a later pass over the same ground.
  const Pose2D at_progress = point_at(progress_);
  const double gap = std::hypot(pose.x - at_progress.x, pose.y - at_progress.y);
  const double window_end = std::min(total, progress_ + std::max(params_.lookahead, gap) + kWindowSlack);
  double best_d = INFINITY, best_s = progress_;
  struct Candidate {
    double d, s;
    size_t seg;
  };
  std::vector<Candidate> candidates;
  for (size_t i = segment_; i + 1 < path_.size() && cumulative_[i] <= window_end; ++i) {
    const double s0 = std::max(cumulative_[i], progress_);
    const double s1 = std::min(cumulative_[i + 1], window_end);
    const double len = cumulative_[i + 1] - cumulative_[i];
    if (s1 < s0) continue;
    const Pose2D& a = path_[i];
    const Pose2D& b = path_[i + 1];
    double s = s0;
    if (len > 0.0) {
      const double u = ((pose.x - a.x) * (b.x - a.x) + (pose.y - a.y) * (b.y - a.y)) / (len * len);
      s = std::clamp(cumulative_[i] + u * len, s0, s1);
    }
    const double t = len > 0.0 ? (s - cumulative_[i]) / len : 0.0;
    const double px = a.x + t * (b.x - a.x), py = a.y + t * (b.y - a.y);
    const double d = std::hypot(pose.x - px, pose.y - py);
    candidates.push_back({d, s, i});
    best_d = std::min(best_d, d);
  }
  for (const Candidate& c : candidates) {
    if (c.d <= best_d + kTieDistance && c.s >= best_s) {
      best_s = c.s;
      segment_ = std::max(segment_, c.seg);
    }
  }
  progress_ = std::max(progress_, best_s);

  // Carrot (eq. 15): lookahead further along the path, or the target itself near the end.
  const bool carrot_is_target = progress_ + params_.lookahead >= total;
  carrot_ = carrot_is_target ? target : point_at(progress_ + params_.lookahead);

  const double d_target = std::hypot(target.x - pose.x, target.y - pose.y);
  if (aligning_ || (carrot_is_target && d_target < params_.position_tolerance)) {
    // Target position reached: turn in place to the target heading.
    aligning_ = true;
    const double err = angle_diff(target.theta, pose.theta);
    if (!params_.align_final_heading || std::abs(err) < params_.heading_tolerance_deg * kDegToRad) {
      done_ = true;
      return {};
    }
    return {0.0, clamp_omega(params_.k_alpha * err)};
  }

  // Eqs. 16-20.
  const double d_fwd = std::hypot(carrot_.x - pose.x, carrot_.y - pose.y);
  const double theta_c = std::atan2(carrot_.y - pose.y, carrot_.x - pose.x);
  const double alpha = angle_diff(theta_c, pose.theta);
  const double beta = angle_diff(target.theta, alpha + pose.theta);
  VelocityCommand cmd;
  cmd.v = std::min(params_.max_speed, params_.kp * d_fwd);
  cmd.omega = clamp_omega(params_.k_alpha * alpha + params_.k_beta * beta);
  if (std::abs(alpha) > turn_limit) {
    cmd.v = 0.0;
  }
  return cmd;
}

}  // namespace botlab::motion
