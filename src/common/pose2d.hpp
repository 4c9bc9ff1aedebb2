#pragma once
// 2D rigid-body pose math: angle wrapping, composition, inverse, relative pose, and
// interpolation between two time-stamped poses.
#include <cstdint>

namespace botlab {

/// Wraps an angle to (-pi, pi].
double wrap_angle(double angle);

/// Smallest signed difference a - b, wrapped to (-pi, pi].
double angle_diff(double a, double b);

struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

/// a ⊕ b: the pose b expressed in a's frame, mapped into the frame a is expressed in.
Pose2D compose(const Pose2D& a, const Pose2D& b);

/// The inverse transform: compose(p, inverse(p)) is the identity.
Pose2D inverse(const Pose2D& p);

/// Pose of `to` in the frame of `from`: compose(inverse(from), to).
Pose2D relative(const Pose2D& from, const Pose2D& to);

/// Euclidean distance between the positions of two poses.
double distance(const Pose2D& a, const Pose2D& b);

struct StampedPose {
  int64_t utime = 0;
  Pose2D pose;
};

/// Linear interpolation in position and shortest-arc interpolation in heading at `utime`.
/// Outside [a.utime, b.utime] the result is extrapolated linearly; equal stamps return b.
Pose2D interpolate(const StampedPose& a, const StampedPose& b, int64_t utime);

}  // namespace botlab
