// slam_reset: switches mbot_slam's mode (MBOT_SYSTEM_RESET), as the UMich stack's GUI does, and
// waits until SLAM_STATUS reports the mode (two reports after the request, so not one sent before
// the request was handled). Exit 0 then, 1 if mbot_slam did not report it within --timeout s.
//   slam_reset --mode localization_only [--retain-pose] [--map FILE]
#include <mbot_lcm_msgs/mbot_slam_reset_t.hpp>
#include <mbot_lcm_msgs/slam_status_t.hpp>
#include <spdlog/spdlog.h>

#include <map>

#include "common/channels.hpp"
#include "common/cli.hpp"
#include "common/lcm_bus.hpp"
#include "common/run_main.hpp"
#include "common/time.hpp"

int main(int argc, char** argv) {
  using namespace botlab;
  cli::App app{"slam_reset: switch mbot_slam's mode or map (MBOT_SYSTEM_RESET) and wait for SLAM_STATUS to show it"};
  const std::map<std::string, int> codes{{"mapping_only", 0}, {"action_only", 1}, {"localization_only", 2},
                                         {"full_slam", 3},    {"idle", 99}};
  std::string url, mode, map_file;
  bool retain_pose = false;
  double timeout_s = 5.0;
  add_lcm_url_option(app, url);
  app.add_option("--mode", mode, "mapping_only, action_only, localization_only, full_slam or idle")
      ->required()
      ->check(cli::IsMember({"mapping_only", "action_only", "localization_only", "full_slam", "idle"}));
  app.add_option("--map", map_file, "a .map file to switch to (default: SLAM keeps its map)");
  app.add_flag("--retain-pose", retain_pose, "keep the current pose (default: start anew, or relocalize)");
  app.add_option("--timeout", timeout_s, "seconds to wait for SLAM_STATUS")->check(cli::PositiveNumber);
  return run_main(app, argc, argv, "slam_reset", [&] {
    LcmBus bus(resolve_lcm_url(url));
    const int code = codes.at(mode);
    int reports = 0;
    int64_t sent = 0;
    bus.subscribe<mbot_lcm_msgs::slam_status_t>(channels::kSlamStatus, [&](const mbot_lcm_msgs::slam_status_t& s) {
      if (sent > 0 && s.utime > sent && s.slam_mode == code) ++reports;
    });
    mbot_lcm_msgs::mbot_slam_reset_t msg;
    msg.utime = sent = now_utime();
    msg.slam_mode = code;
    msg.slam_map_location = map_file;
    msg.retain_pose = retain_pose ? 1 : 0;
    bus.publish(channels::kSystemReset, msg);
    const int64_t deadline = monotonic_us() + static_cast<int64_t>(timeout_s * 1e6);
    while (reports < 2 && monotonic_us() < deadline) bus.handle_timeout(100);
    if (reports < 2) {
      spdlog::error("slam_reset: SLAM_STATUS did not report {} within {} s (is mbot_slam running, with a map?)", mode,
                    timeout_s);
      return 1;
    }
    spdlog::info("slam_reset: mbot_slam is in {}", mode);
    return 0;
  });
}
