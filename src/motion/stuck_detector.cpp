#include "motion/stuck_detector.hpp"

#include <algorithm>
#include <cmath>

namespace botlab::motion {

namespace {
int64_t us(double s) { return static_cast<int64_t>(std::llround(s * 1e6)); }

// The last sample at or before t (the first one if all are later).
template <class D>
const typename D::value_type& at_or_before(const D& d, int64_t t) {
  auto it = std::upper_bound(d.begin(), d.end(), t, [](int64_t v, const auto& e) { return v < e.t; });
  return it == d.begin() ? d.front() : *(it - 1);
}
}  // namespace

StuckDetector::StuckDetector(const StuckParams& params) : params_(params) {}

void StuckDetector::reset() {
  odom_.clear();
  gyro_.clear();
  scans_.clear();
}

void StuckDetector::on_odometry(const Pose2D& pose, int64_t utime) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) return;
  if (!odom_.empty() && utime <= odom_.back().t) odom_.clear();  // clock went back
  double path = 0.0, turn = 0.0;
  if (!odom_.empty()) {
    const Odom& last = odom_.back();
    path = last.path + std::hypot(pose.x - last.p.x, pose.y - last.p.y);
    turn = last.turn + std::abs(angle_diff(pose.theta, last.p.theta));
  }
  odom_.push_back(Odom{utime, pose, path, turn});
  while (odom_.size() > 2 && odom_.back().t - odom_[1].t > us(params_.window_s * 2)) odom_.pop_front();
}

void StuckDetector::on_gyro(double wz, int64_t utime) {
  if (!std::isfinite(wz)) return;
  if (!gyro_.empty() && utime <= gyro_.back().t) {
    if (utime < gyro_.back().t) gyro_.clear();
    else return;
  }
  double angle = 0.0;
  if (!gyro_.empty()) angle = gyro_.back().angle + wz * static_cast<double>(utime - gyro_.back().t) * 1e-6;
  gyro_.push_back(Gyro{utime, angle});
  while (gyro_.size() > 2 && gyro_.back().t - gyro_[1].t > us(params_.window_s * 2)) gyro_.pop_front();
}

double StuckDetector::inlier_share(const std::vector<Point2>& before, const std::vector<Point2>& now,
                                   const Pose2D& motion, double tolerance) {
  if (before.size() < 20 || now.size() < 20) return -1.0;
  // A static point p seen from the first pose appears at motion^-1 * p from the second.
  const Pose2D inv = inverse(motion);
  const double c = std::cos(inv.theta), s = std::sin(inv.theta);
  std::vector<Point2> moved;
  moved.reserve(before.size());
  for (const Point2& p : before) moved.push_back({inv.x + c * p.x - s * p.y, inv.y + s * p.x + c * p.y});
  const double tol2 = tolerance * tolerance;
  int64_t inliers = 0;
  for (const Point2& q : now) {
    for (const Point2& p : moved) {
      const double dx = p.x - q.x, dy = p.y - q.y;
      if (dx * dx + dy * dy <= tol2) {
        ++inliers;
        break;
      }
    }
  }
  return static_cast<double>(inliers) / static_cast<double>(now.size());
}

bool StuckDetector::on_scan(const std::vector<Point2>& points, int64_t utime) {
  if (!params_.enabled) return false;
  if (!scans_.empty() && utime <= scans_.back().t) scans_.clear();
  scans_.push_back(Scan{utime, points});
  const int64_t window = us(params_.window_s);
  while (scans_.size() > 2 && utime - scans_[1].t >= window) scans_.pop_front();
  if (stop_active(utime) || scans_.size() < 2 || odom_.size() < 2) return false;
  const Scan& first = scans_.front();
  if (utime - first.t < window) return false;
  if (odom_.front().t > first.t || odom_.back().t < utime - window / 4) return false;  // odometry does not cover it
  const Odom& o0 = at_or_before(odom_, first.t);
  const Odom& o1 = at_or_before(odom_, utime);
  const double moved = o1.path - o0.path;
  const double turned = o1.turn - o0.turn;
  last_odom_distance_ = moved;
  if (moved < params_.min_odometry_distance && turned < params_.min_odometry_rotation) return false;
  const double f_still = inlier_share(first.points, scans_.back().points, Pose2D{}, params_.inlier_distance);
  const double f_moved =
      inlier_share(first.points, scans_.back().points, relative(o0.p, o1.p), params_.inlier_distance);
  if (f_still < 0.0 || f_moved < 0.0) return false;
  last_still_ = f_still;
  last_evidence_ = f_still - f_moved;
  if (f_still < params_.min_still_inliers || last_evidence_ < params_.min_evidence) return false;
  if (turned >= params_.min_odometry_rotation && gyro_.size() >= 2 && gyro_.front().t <= first.t) {
    const double gyro_turn = std::abs(at_or_before(gyro_, utime).angle - at_or_before(gyro_, first.t).angle);
    if (gyro_turn >= params_.max_gyro_fraction * turned && moved < params_.min_odometry_distance) return false;
  }
  ++detections_;
  hold_until_ = utime + us(params_.hold_s);
  reset();
  return true;
}

bool StuckDetector::stop_active(int64_t utime) const { return hold_until_ >= 0 && utime < hold_until_; }

}  // namespace botlab::motion
