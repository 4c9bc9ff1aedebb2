#include "common/pose_buffer.hpp"

#include <algorithm>
#include <cmath>

#include "common/time.hpp"

namespace botlab {
namespace {

auto by_time() {
  return [](const StampedPose& p, int64_t v) { return p.utime < v; };
}

}  // namespace

PoseBuffer PoseBuffer::from(const std::vector<StampedPose>& poses) {
  PoseBuffer b(std::max<size_t>(poses.size(), 1));
  for (const StampedPose& p : poses) b.add(p);
  return b;
}

bool PoseBuffer::add(const StampedPose& p) {
  if (!std::isfinite(p.pose.x) || !std::isfinite(p.pose.y) || !std::isfinite(p.pose.theta)) return false;
  if (!poses_.empty() && p.utime <= poses_.back().utime) return false;
  poses_.push_back(p);
  while (poses_.size() > capacity_) poses_.pop_front();
  if (max_span_us_ > 0) {
    while (poses_.size() > 2 && span_us(poses_.front().utime, poses_.back().utime) > static_cast<double>(max_span_us_)) {
      poses_.pop_front();
    }
  }
  return true;
}

std::optional<Pose2D> PoseBuffer::at(int64_t t, int64_t max_gap_us) const {
  if (poses_.empty()) return std::nullopt;
  if (t <= poses_.front().utime) {
    if (span_us(t, poses_.front().utime) > static_cast<double>(max_gap_us)) return std::nullopt;
    return poses_.front().pose;
  }
  if (t >= poses_.back().utime) {
    if (span_us(poses_.back().utime, t) > static_cast<double>(max_gap_us)) return std::nullopt;
    return poses_.back().pose;
  }
  const auto it = std::lower_bound(poses_.begin(), poses_.end(), t, by_time());
  const StampedPose& b = *it;
  const StampedPose& a = *(it - 1);
  if (span_us(a.utime, b.utime) > 2.0 * static_cast<double>(max_gap_us)) return std::nullopt;
  return interpolate(a, b, t);
}

std::optional<Pose2D> PoseBuffer::between(int64_t t, int64_t max_gap_us) const {
  if (poses_.empty() || t < poses_.front().utime || t > poses_.back().utime) return std::nullopt;
  const auto it = std::lower_bound(poses_.begin(), poses_.end(), t, by_time());
  if (it->utime == t) return it->pose;
  const StampedPose& b = *it;
  const StampedPose& a = *(it - 1);
  if (span_us(a.utime, b.utime) > static_cast<double>(max_gap_us)) return std::nullopt;
  return interpolate(a, b, t);
}

std::optional<Pose2D> PoseBuffer::nearest(int64_t t, int64_t tolerance_us) const {
  if (poses_.empty()) return std::nullopt;
  const auto it = std::lower_bound(poses_.begin(), poses_.end(), t, by_time());
  std::optional<Pose2D> out;
  double best = INFINITY;
  for (auto c : {it, it == poses_.begin() ? it : it - 1}) {
    if (c == poses_.end()) continue;
    const double d = std::abs(span_us(t, c->utime));
    if (d < best) {
      best = d;
      out = c->pose;
    }
  }
  if (!(best <= static_cast<double>(tolerance_us))) return std::nullopt;
  return out;
}

}  // namespace botlab
