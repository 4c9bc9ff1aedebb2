#include "motion/paths.hpp"

#include <cmath>
#include <numbers>

#include "common/conversions.hpp"

namespace botlab::motion {

std::vector<Pose2D> square_path(const Pose2D& start, double side, int loops) {
  std::vector<Pose2D> out{start};
  const double c = std::cos(start.theta), s = std::sin(start.theta);
  // Corners in the start frame: (side, 0), (side, side), (0, side), (0, 0).
  const double cx[4] = {side, side, 0.0, 0.0}, cy[4] = {0.0, side, side, 0.0};
  for (int loop = 0; loop < loops; ++loop) {
    for (int k = 0; k < 4; ++k) {
      const double heading = start.theta + (k + 1) * 0.5 * std::numbers::pi;
      out.push_back({start.x + c * cx[k] - s * cy[k], start.y + s * cx[k] + c * cy[k], wrap_angle(heading)});
    }
  }
  if (out.size() > 1) out.back().theta = start.theta;
  return out;
}

std::vector<Pose2D> waypoint_path(const Pose2D& current, const std::vector<Point2>& waypoints) {
  std::vector<Pose2D> out{current};
  for (size_t i = 0; i < waypoints.size(); ++i) {
    const Point2 prev = i == 0 ? Point2{current.x, current.y} : waypoints[i - 1];
    const Point2& p = waypoints[i];
    double heading = out.back().theta;
    if (std::hypot(p.x - prev.x, p.y - prev.y) > 1e-9) heading = std::atan2(p.y - prev.y, p.x - prev.x);
    out.push_back({p.x, p.y, heading});
  }
  return out;
}

mbot_lcm_msgs::path2D_t to_path_message(const std::vector<Pose2D>& poses, int64_t utime) {
  mbot_lcm_msgs::path2D_t msg;
  msg.utime = utime;
  msg.path_length = static_cast<int32_t>(poses.size());
  for (const Pose2D& p : poses) msg.path.push_back(to_lcm(p, utime));
  return msg;
}

}  // namespace botlab::motion
