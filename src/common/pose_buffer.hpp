#pragma once
// botlab's one buffer of stamped poses (odometry, true or external poses): time-ordered, bounded
// by count and optionally by time span, with interpolation. Out-of-order, duplicate and
// non-finite poses are refused. SLAM looks up odometry at scan times with it, the motion
// controller extrapolates a SLAM pose by the odometry since, and the evaluation finds the truth
// at an estimate's time.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "common/pose2d.hpp"

namespace botlab {

class PoseBuffer {
 public:
  /// Keeps at most `capacity` poses and, when max_span_us > 0, none older than max_span_us
  /// before the newest (at least two stay).
  explicit PoseBuffer(size_t capacity = 20000, int64_t max_span_us = 0) : capacity_(capacity), max_span_us_(max_span_us) {}
  /// The poses of a time-ordered vector (those out of order or non-finite are dropped).
  static PoseBuffer from(const std::vector<StampedPose>& poses);

  /// False (and nothing stored) for a stamp not after the newest one or a non-finite pose.
  bool add(const StampedPose& pose);
  /// The pose at t: interpolated between its neighbours unless they lie more than 2 max_gap_us
  /// apart; before the oldest or after the newest, the end pose when within max_gap_us of it.
  std::optional<Pose2D> at(int64_t t, int64_t max_gap_us) const;
  /// The pose at t strictly within [oldest, newest], interpolated between neighbours at most
  /// max_gap_us apart; nullopt outside (no extrapolation).
  std::optional<Pose2D> between(int64_t t, int64_t max_gap_us = INT64_MAX) const;
  /// The stored pose nearest to t if it lies within tolerance_us.
  std::optional<Pose2D> nearest(int64_t t, int64_t tolerance_us) const;

  bool empty() const { return poses_.empty(); }
  size_t size() const { return poses_.size(); }
  int64_t newest() const { return poses_.empty() ? INT64_MIN : poses_.back().utime; }
  int64_t oldest() const { return poses_.empty() ? INT64_MAX : poses_.front().utime; }
  /// The newest pose (the buffer must not be empty).
  const StampedPose& back() const { return poses_.back(); }
  void clear() { poses_.clear(); }

 private:
  size_t capacity_;
  int64_t max_span_us_;
  std::deque<StampedPose> poses_;
};

}  // namespace botlab
