#include "common/pose2d.hpp"

#include <cmath>
#include <numbers>

#include "common/time.hpp"

namespace botlab {

double wrap_angle(double angle) {
  if (!std::isfinite(angle)) {
    return angle;
  }
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle + std::numbers::pi, kTwoPi);
  if (wrapped <= 0.0) {
    wrapped += kTwoPi;
  }
  return wrapped - std::numbers::pi;
}

double angle_diff(double a, double b) { return wrap_angle(a - b); }

Pose2D compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.theta);
  const double s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrap_angle(a.theta + b.theta)};
}

Pose2D inverse(const Pose2D& p) {
  const double c = std::cos(p.theta);
  const double s = std::sin(p.theta);
  return {-c * p.x - s * p.y, s * p.x - c * p.y, wrap_angle(-p.theta)};
}

Pose2D relative(const Pose2D& from, const Pose2D& to) { return compose(inverse(from), to); }

double distance(const Pose2D& a, const Pose2D& b) { return std::hypot(a.x - b.x, a.y - b.y); }

Pose2D interpolate(const StampedPose& a, const StampedPose& b, int64_t utime) {
  if (b.utime == a.utime) {
    return b.pose;
  }
  const double f = span_us(a.utime, utime) / span_us(a.utime, b.utime);
  return {a.pose.x + f * (b.pose.x - a.pose.x), a.pose.y + f * (b.pose.y - a.pose.y),
          wrap_angle(a.pose.theta + f * angle_diff(b.pose.theta, a.pose.theta))};
}

}  // namespace botlab
