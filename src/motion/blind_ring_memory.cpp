#include "motion/blind_ring_memory.hpp"

#include <cmath>

namespace botlab::motion {

BlindRingMemory::BlindRingMemory(const BlindRingParams& params, const Pose2D& lidar) : params_(params), lidar_(lidar) {}

void BlindRingMemory::add_scan(const std::vector<Point2>& points, const Pose2D& odometry, int64_t utime) {
  if (!params_.enabled) return;
  const auto keep_us = static_cast<int64_t>(params_.keep_s * 1e6);
  while (!points_.empty() && (utime - points_.front().utime > keep_us || points_.front().utime > utime)) {
    points_.pop_front();
  }
  if (!std::isfinite(odometry.x) || !std::isfinite(odometry.y) || !std::isfinite(odometry.theta)) return;
  const double c = std::cos(odometry.theta), s = std::sin(odometry.theta);
  for (const Point2& p : points) {
    if (std::hypot(p.x - lidar_.x, p.y - lidar_.y) >= params_.remember_within) continue;
    points_.push_back({{odometry.x + c * p.x - s * p.y, odometry.y + s * p.x + c * p.y}, utime});
  }
}

std::vector<Point2> BlindRingMemory::blind_points(const Pose2D& odometry, int64_t now) const {
  std::vector<Point2> out;
  if (!params_.enabled) return out;
  const auto keep_us = static_cast<int64_t>(params_.keep_s * 1e6);
  const double c = std::cos(odometry.theta), s = std::sin(odometry.theta);
  for (const Remembered& r : points_) {
    if (now - r.utime > keep_us) continue;
    const double dx = r.world.x - odometry.x, dy = r.world.y - odometry.y;
    const Point2 p{c * dx + s * dy, -s * dx + c * dy};  // robot frame
    if (std::hypot(p.x - lidar_.x, p.y - lidar_.y) < params_.blind_range) out.push_back(p);
  }
  return out;
}

}  // namespace botlab::motion
