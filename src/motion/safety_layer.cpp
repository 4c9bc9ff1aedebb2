#include "motion/safety_layer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace botlab::motion {

const char* to_string(SafetyZone zone) {
  switch (zone) {
    case SafetyZone::kClear: return "clear";
    case SafetyZone::kSlowdown: return "slowdown";
    case SafetyZone::kStop: return "stop";
    case SafetyZone::kStale: return "stale";
  }
  return "?";
}

std::vector<Point2> scan_points(const mbot_lcm_msgs::lidar_t& scan, const Pose2D& mount, double min_range,
                                double max_range) {
  std::vector<Point2> points;
  const size_t n = std::min({static_cast<size_t>(std::max(scan.num_ranges, 0)), scan.ranges.size(), scan.thetas.size()});
  points.reserve(n);
  const double c = std::cos(mount.theta), s = std::sin(mount.theta);
  for (size_t i = 0; i < n; ++i) {
    const double r = scan.ranges[i], th = scan.thetas[i];
    if (!std::isfinite(r) || !std::isfinite(th) || r < min_range || r > max_range) continue;
    const double lx = r * std::cos(th), ly = r * std::sin(th);
    points.push_back(Point2{mount.x + c * lx - s * ly, mount.y + s * lx + c * ly});
  }
  return points;
}

SafetyLayer::SafetyLayer(const SafetyParams& params, double footprint_radius)
    : params_(params), radius_(footprint_radius) {}

double SafetyLayer::stopping_distance(double v) const {
  v = std::abs(v);
  const double a = std::max(params_.max_deceleration, 1e-3);
  return v * params_.reaction_time_s + v * v / (2.0 * a);
}

double SafetyLayer::allowed_speed(double gap) const {
  const double room = gap - params_.stop_margin;
  if (!(room > 0.0)) return 0.0;
  const double a = std::max(params_.max_deceleration, 1e-3);
  const double t = std::max(params_.reaction_time_s, 0.0);
  return a * (-t + std::sqrt(t * t + 2.0 * room / a));
}

std::optional<double> SafetyLayer::free_travel(double v, double omega, const std::vector<Point2>& points) const {
  if (v == 0.0) return std::nullopt;
  const double sign = v > 0.0 ? 1.0 : -1.0;
  // Mirror x when reversing: the motion is then forward, and the turn sense flips.
  const double speed = std::abs(v);
  const double w = sign * omega;
  const double band = radius_ + std::max(params_.side_margin, 0.0);
  const double r2 = radius_ * radius_;
  std::optional<double> best;
  auto consider = [&](double gap) {
    if (!best || gap < *best) best = gap;
  };
  const bool straight = std::abs(w) < 1e-6 || std::abs(speed / w) > 100.0;
  if (straight) {
    for (const Point2& p : points) {
      const double x = sign * p.x, y = p.y;
      if (x <= 0.0 || std::abs(y) >= band) continue;
      consider(x - std::sqrt(std::max(0.0, r2 - y * y)));
    }
    return best;
  }
  const double R = speed / w;  // signed: > 0 turns left, the centre at (0, R)
  const double absR = std::abs(R);
  const double start_angle = std::atan2(-R, 0.0);
  const double max_arc = params_.max_arc_angle_deg * std::numbers::pi / 180.0;
  const double two_pi = 2.0 * std::numbers::pi;
  for (const Point2& p : points) {
    const double x = sign * p.x, y = p.y;
    const double d = std::hypot(x, y - R);
    const double e = d - absR;  // offset of the point from the centre's arc
    if (std::abs(e) >= band) continue;
    double phi = w > 0.0 ? std::atan2(y - R, x) - start_angle : start_angle - std::atan2(y - R, x);
    phi = std::fmod(phi, two_pi);
    if (phi < 0.0) phi += two_pi;
    if (phi > max_arc) continue;
    consider(absR * phi - std::sqrt(std::max(0.0, r2 - e * e)));
  }
  return best;
}

SafetyResult SafetyLayer::limit(const VelocityCommand& cmd, const std::vector<Point2>* points, double scan_age_s) const {
  SafetyResult out;
  out.command = cmd;
  if (!params_.enabled || cmd.v == 0.0 || !std::isfinite(cmd.v)) {
    return out;  // rotation in place: a disc sweeps nothing new
  }
  if (points == nullptr || !(scan_age_s <= params_.max_scan_age_s)) {
    out.zone = SafetyZone::kStale;
    if (params_.stale_scan_stops) {
      out.command.v = 0.0;
      out.limited = true;
    }
    return out;
  }
  const std::optional<double> gap = free_travel(cmd.v, cmd.omega, *points);
  if (!gap) return out;
  out.gap = *gap;
  const double speed = std::abs(cmd.v);
  const double effective = *gap - speed * std::max(scan_age_s, 0.0);  // driven since the scan
  const double allowed = allowed_speed(effective);
  if (speed > allowed) {
    out.command.v = std::copysign(allowed, cmd.v);
    out.limited = true;
    out.zone = allowed <= 0.0 ? SafetyZone::kStop : SafetyZone::kSlowdown;
  } else if (effective <= params_.stop_margin + stopping_distance(speed) + params_.slowdown_distance) {
    out.zone = SafetyZone::kSlowdown;
  }
  return out;
}

}  // namespace botlab::motion
