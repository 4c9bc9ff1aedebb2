#pragma once
// Shared by drive_square and drive_maze: wait for the robot's pose, publish a path on
// CONTROLLER_PATH and resend it every second until mbot_motion_controller acknowledges it.
#include <mbot_lcm_msgs/mbot_message_received_t.hpp>

#include <atomic>
#include <csignal>
#include <functional>
#include <optional>
#include <spdlog/spdlog.h>
#include <string>
#include <vector>

#include "common/channels.hpp"
#include "common/conversions.hpp"
#include "common/lcm_bus.hpp"
#include "common/time.hpp"
#include "motion/paths.hpp"

namespace botlab::motion {

/// Set by SIGTERM / SIGINT (installed by publish_path_until_acknowledged): stop and exit 0.
inline std::atomic<bool> g_drive_stop{false};
inline void on_drive_stop(int) { g_drive_stop = true; }

/// Returns the process exit code: 0 acknowledged (or stopped by a signal), 1 no pose or no
/// acknowledgement in time.
inline int publish_path_until_acknowledged(LcmBus& bus, const std::function<std::vector<Pose2D>(const Pose2D&)>& make_path,
                                           double timeout_s) {
  std::signal(SIGINT, on_drive_stop);
  std::signal(SIGTERM, on_drive_stop);
  std::optional<Pose2D> odom, slam;
  bool acked = false;
  int64_t sent_utime = -1;
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kOdometry, [&](const mbot_lcm_msgs::pose2D_t& p) { odom = from_lcm(p); });
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kSlamPose, [&](const mbot_lcm_msgs::pose2D_t& p) { slam = from_lcm(p); });
  bus.subscribe<mbot_lcm_msgs::mbot_message_received_t>(
      channels::kMessageConfirm, [&](const mbot_lcm_msgs::mbot_message_received_t& m) {
        if (m.channel == channels::kControllerPath && m.creation_time == sent_utime) acked = true;
      });
  const int64_t deadline = monotonic_us() + static_cast<int64_t>(timeout_s * 1e6);
  while (!odom && !slam && !g_drive_stop && monotonic_us() < deadline) bus.handle_timeout(50);
  if (g_drive_stop) return 0;
  if (!odom && !slam) {
    spdlog::error("no MBOT_ODOMETRY or SLAM_POSE within {} s", timeout_s);
    return 1;
  }
  const Pose2D start = slam ? *slam : *odom;
  const std::vector<Pose2D> poses = make_path(start);
  const auto msg = to_path_message(poses, now_utime());
  sent_utime = msg.utime;
  int64_t next_send = 0;
  while (!acked && !g_drive_stop && monotonic_us() < deadline) {
    if (monotonic_us() >= next_send) {
      bus.publish(channels::kControllerPath, msg);
      next_send = monotonic_us() + 1000000;
    }
    bus.handle_timeout(50);
  }
  if (g_drive_stop) return 0;
  if (!acked) {
    spdlog::error("path of {} poses not acknowledged on MSG_CONFIRM within {} s", poses.size(), timeout_s);
    return 1;
  }
  spdlog::info("path of {} poses from ({:.3f}, {:.3f}, {:.3f}) acknowledged", poses.size(), start.x, start.y, start.theta);
  return 0;
}

}  // namespace botlab::motion
