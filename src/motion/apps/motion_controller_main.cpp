// mbot_motion_controller: follows CONTROLLER_PATH with the carrot controller and publishes
// MBOT_VEL_CMD (see motion/motion_node.hpp for the behaviour).
#include <mbot_lcm_msgs/mbot_message_received_t.hpp>

#include <atomic>
#include <csignal>
#include <spdlog/spdlog.h>

#include "common/channels.hpp"
#include "common/cli.hpp"
#include "common/lcm_bus.hpp"
#include "common/params.hpp"
#include "common/time.hpp"
#include "motion/motion_node.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  using namespace botlab;
  CLI::App app{"mbot_motion_controller: carrot-following path controller (CONTROLLER_PATH -> MBOT_VEL_CMD)"};
  std::string url;
  add_lcm_url_option(app, url);
  double duration_s = 0.0;
  app.add_option("--duration", duration_s, "exit after this many seconds (0 = run until SIGINT/SIGTERM)");
  motion::MotionNodeParams params;
  params::Binder binder(app);
  binder.bind("motion", params);
  CLI11_PARSE(app, argc, argv);
  try {
    if (!binder.apply()) return 0;
  } catch (const params::ParamError& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  if (!(params.command_rate_hz >= 1.0 && params.command_rate_hz <= 1000.0)) {
    spdlog::error("motion.command_rate_hz must be in [1, 1000], got {}", params.command_rate_hz);
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  try {
    LcmBus bus(resolve_lcm_url(url));
    motion::MotionNode node(params);
    bus.subscribe<mbot_lcm_msgs::path2D_t>(channels::kControllerPath, [&](const mbot_lcm_msgs::path2D_t& path) {
      const auto ack = node.on_path(path, now_utime());
      if (ack) bus.publish(channels::kMessageConfirm, *ack);
    });
    bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kSlamPose,
                                           [&](const mbot_lcm_msgs::pose2D_t& p) { node.on_slam_pose(p, now_utime()); });
    bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kOdometry,
                                           [&](const mbot_lcm_msgs::pose2D_t& p) { node.on_odometry(p, now_utime()); });
    bus.subscribe<mbot_lcm_msgs::timestamp_t>(channels::kTimesync, [&](const mbot_lcm_msgs::timestamp_t& t) {
      node.on_timesync(t, now_utime());
    });

    spdlog::info("mbot_motion_controller: subscribed on {}, waiting for MBOT_TIMESYNC", resolve_lcm_url(url));
    const int64_t period_us = static_cast<int64_t>(1e6 / params.command_rate_hz);
    const int64_t start = monotonic_us();
    int64_t next_tick = start;
    while (!g_stop) {
      const int64_t now_mono = monotonic_us();
      if (duration_s > 0.0 && static_cast<double>(now_mono - start) > duration_s * 1e6) break;
      if (now_mono >= next_tick) {
        if (const auto cmd = node.tick(now_utime())) bus.publish(channels::kVelCmd, *cmd);
        next_tick += period_us;
        if (next_tick < now_mono) next_tick = now_mono + period_us;  // fell behind: do not burst
        continue;
      }
      const int wait_ms = static_cast<int>((next_tick - now_mono + 999) / 1000);
      if (bus.handle_timeout(wait_ms) < 0 && !g_stop) {
        spdlog::error("LCM handle failed");
        return 1;
      }
    }
    if (node.synced()) {  // leave the robot stopped
      mbot_lcm_msgs::twist2D_t zero{};
      zero.utime = now_utime();
      bus.publish(channels::kVelCmd, zero);
    }
    spdlog::info("mbot_motion_controller: {} paths accepted, {} rejected, {} undecodable messages",
                 node.paths_accepted(), node.rejected_paths(), bus.total_decode_failures());
  } catch (const std::exception& e) {
    spdlog::error("mbot_motion_controller: {}", e.what());
    return 1;
  }
  return 0;
}
