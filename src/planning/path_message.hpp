#pragma once
// Paths as path2D_t (CONTROLLER_PATH): path[0] is the robot's current pose, utime the creation
// time the controller echoes back on MSG_CONFIRM.
#include <mbot_lcm_msgs/path2D_t.hpp>

#include <vector>

#include "common/conversions.hpp"
#include "common/pose2d.hpp"

namespace botlab::planning {

inline mbot_lcm_msgs::path2D_t to_path_message(const std::vector<Pose2D>& poses, int64_t utime) {
  mbot_lcm_msgs::path2D_t msg;
  msg.utime = utime;
  msg.path_length = static_cast<int32_t>(poses.size());
  msg.path.reserve(poses.size());
  for (const Pose2D& p : poses) {
    msg.path.push_back(botlab::to_lcm(p, utime));
  }
  return msg;
}

}  // namespace botlab::planning
