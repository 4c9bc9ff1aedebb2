#pragma once
// Conversions between botlab's math types and the mbot_lcm_msgs wire types.
#include <mbot_lcm_msgs/pose2D_t.hpp>

#include "common/pose2d.hpp"

namespace botlab {

inline Pose2D from_lcm(const mbot_lcm_msgs::pose2D_t& p) { return {p.x, p.y, p.theta}; }

inline mbot_lcm_msgs::pose2D_t to_lcm(const Pose2D& p, int64_t utime) {
  mbot_lcm_msgs::pose2D_t out;
  out.utime = utime;
  out.x = static_cast<float>(p.x);
  out.y = static_cast<float>(p.y);
  out.theta = static_cast<float>(p.theta);
  return out;
}

inline StampedPose stamped(const mbot_lcm_msgs::pose2D_t& p) { return {p.utime, from_lcm(p)}; }

}  // namespace botlab
