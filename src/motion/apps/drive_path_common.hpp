#pragma once
// Shared by drive_square and drive_maze: wait for the robot's pose, then send a path on
// CONTROLLER_PATH and see it through (motion/path_sender.hpp): re-sent every second until
// mbot_motion_controller acknowledges it, followed along its waypoints until the robot has
// driven it, and re-sent (what remains of it) when the controller restarts.
#include <mbot_lcm_msgs/mbot_message_received_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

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
#include "motion/path_sender.hpp"
#include "motion/paths.hpp"

namespace botlab::motion {

/// Set by SIGTERM / SIGINT (installed by drive_path): stop and exit 0.
inline std::atomic<bool> g_drive_stop{false};
inline void on_drive_stop(int) { g_drive_stop = true; }

/// Returns the process exit code: 0 when the robot has driven the path (or stopped by a signal),
/// 1 if no pose or no acknowledgement came within timeout_s, or the path was not finished
/// within finish_timeout_s (0: no limit).
inline int drive_path(LcmBus& bus, const std::function<std::vector<Pose2D>(const Pose2D&)>& make_path,
                      double timeout_s, double finish_timeout_s) {
  std::signal(SIGINT, on_drive_stop);
  std::signal(SIGTERM, on_drive_stop);
  std::optional<Pose2D> odom, slam;
  int64_t slam_at = 0;
  std::optional<PathSender> sender;
  auto current = [&]() -> std::optional<Pose2D> {
    // SLAM_POSE while it is fresh (the controller's choice too), else odometry.
    if (slam && monotonic_us() - slam_at < 500'000) return slam;
    return odom ? odom : slam;
  };
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kOdometry, [&](const mbot_lcm_msgs::pose2D_t& p) {
    odom = from_lcm(p);
    if (sender && current()) sender->on_pose(*current());
  });
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kSlamPose, [&](const mbot_lcm_msgs::pose2D_t& p) {
    slam = from_lcm(p);
    slam_at = monotonic_us();
    if (sender) sender->on_pose(*slam);
  });
  bus.subscribe<mbot_lcm_msgs::mbot_message_received_t>(
      channels::kMessageConfirm, [&](const mbot_lcm_msgs::mbot_message_received_t& m) {
        if (sender && m.channel == channels::kControllerPath) sender->on_ack(m.creation_time);
      });
  bus.subscribe<mbot_lcm_msgs::twist2D_t>(channels::kVelCmd, [&](const mbot_lcm_msgs::twist2D_t&) {
    if (sender) sender->on_command(monotonic_us());
  });
  const int64_t deadline = monotonic_us() + static_cast<int64_t>(timeout_s * 1e6);
  while (!odom && !slam && !g_drive_stop && monotonic_us() < deadline) bus.handle_timeout(50);
  if (g_drive_stop) return 0;
  if (!odom && !slam) {
    spdlog::error("no MBOT_ODOMETRY or SLAM_POSE within {} s", timeout_s);
    return 1;
  }
  const Pose2D start = *current();
  sender.emplace(make_path(start));
  const size_t n = sender->path().size();
  const int64_t finish_deadline =
      finish_timeout_s > 0.0 ? monotonic_us() + static_cast<int64_t>(finish_timeout_s * 1e6) : INT64_MAX;
  int64_t ack_deadline = deadline;
  bool was_acked = false;
  int restarts = 0;
  while (!g_drive_stop && !sender->done()) {
    const int64_t now = monotonic_us();
    if (const auto msg = sender->tick(now, now_utime())) bus.publish(channels::kControllerPath, *msg);
    if (sender->controller_restarts() != restarts) {
      restarts = sender->controller_restarts();
      spdlog::warn("the controller restarted: sending the remaining {} waypoints again", n - sender->progress());
      ack_deadline = now + static_cast<int64_t>(timeout_s * 1e6);
    }
    if (sender->acknowledged() && !was_acked) {
      spdlog::info("path of {} poses from ({:.3f}, {:.3f}, {:.3f}) acknowledged", n, start.x, start.y, start.theta);
    }
    was_acked = sender->acknowledged();
    if (!sender->acknowledged() && now > ack_deadline) {
      spdlog::error("path of {} poses not acknowledged on MSG_CONFIRM within {} s", n, timeout_s);
      return 1;
    }
    if (now > finish_deadline) {
      spdlog::error("path not driven within {} s ({} of {} waypoints passed)", finish_timeout_s, sender->progress(), n);
      return 1;
    }
    bus.handle_timeout(20);
  }
  if (sender->done()) spdlog::info("path of {} poses driven", n);
  return 0;
}

}  // namespace botlab::motion
