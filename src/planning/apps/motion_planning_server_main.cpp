// motion_planning_server: answers each PATH_REQUEST with a CONTROLLER_PATH planned by A* on the
// latest SLAM_MAP from the latest SLAM_POSE (require_plan = false: a straight path to the goal).
// A failed plan is published as the start pose alone (the controller then stops), with the
// reason logged. Malformed or non-finite input is counted and dropped.
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/planner_request_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <optional>

#include "common/channels.hpp"
#include "common/cli.hpp"
#include "common/lcm_bus.hpp"
#include "common/map_file.hpp"
#include "common/params.hpp"
#include "common/run_main.hpp"
#include "common/time.hpp"
#include "planning/astar.hpp"
#include "planning/path_message.hpp"

using namespace botlab;
using namespace botlab::planning;

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
bool plausible(const mbot_lcm_msgs::pose2D_t& p, const PlausibleLimits& limits) {
  return limits.pose(p.x, p.y, p.theta);
}
}  // namespace

int main(int argc, char** argv) {
  botlab::cli::App app{"A* motion planning server: PATH_REQUEST -> CONTROLLER_PATH"};
  std::string url_flag;
  add_lcm_url_option(app, url_flag);
  SearchParams params;
  params::Binder binder(app);
  binder.bind("planning", params);
  return run_main(app, argc, argv, "motion_planning_server", [&] {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const std::string url = resolve_lcm_url(url_flag);
    LcmBus bus(url);
    AStarPlanner planner(params);
    std::optional<mbot_lcm_msgs::occupancy_grid_t> pending_map;
    std::optional<mbot_lcm_msgs::pose2D_t> pose;
    int64_t dropped = 0, bad_goals = 0;
    bus.subscribe<mbot_lcm_msgs::occupancy_grid_t>(channels::kSlamMap,
                                                   [&](const mbot_lcm_msgs::occupancy_grid_t& m) { pending_map = m; });
    bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kSlamPose, [&](const mbot_lcm_msgs::pose2D_t& p) {
      if (plausible(p, params.plausible)) {
        pose = p;
      } else if (++dropped % 100 == 1) {
        spdlog::warn("dropped a non-finite or implausible SLAM_POSE ({} so far)", dropped);
      }
    });
    bus.subscribe<mbot_lcm_msgs::planner_request_t>(channels::kPathRequest, [&](const mbot_lcm_msgs::planner_request_t& req) {
      if (pending_map) {
        try {
          planner.set_map(from_lcm(*pending_map));
        } catch (const std::exception& e) {
          spdlog::warn("dropped a malformed SLAM_MAP: {}", e.what());
        }
        pending_map.reset();
      }
      if (!pose) {
        spdlog::warn("PATH_REQUEST ignored: no SLAM_POSE yet");
        return;
      }
      if (!plausible(req.goal, params.plausible)) {
        if (++bad_goals % 100 == 1) spdlog::warn("PATH_REQUEST ignored: non-finite or implausible goal ({} so far)", bad_goals);
        return;
      }
      if (!planner.has_map() && req.require_plan) {
        spdlog::warn("PATH_REQUEST ignored: no SLAM_MAP yet");
        return;
      }
      const Pose2D start = from_lcm(*pose);
      const Pose2D goal = from_lcm(req.goal);
      std::vector<Pose2D> poses;
      if (!req.require_plan) {
        poses = {start, goal};
      } else {
        const PlanResult r = planner.plan(start, goal);
        if (r.ok()) {
          spdlog::info("path to ({:.2f}, {:.2f}): {} waypoints, {} expansions", goal.x, goal.y, r.path.size(),
                       r.expansions);
        } else {
          spdlog::warn("no path to ({:.2f}, {:.2f}): {}", goal.x, goal.y, r.reason);
        }
        poses = r.path;
      }
      bus.publish(channels::kControllerPath, to_path_message(poses, now_utime()));
    });
    spdlog::info("motion_planning_server on {}", url);
    while (!g_stop) {
      if (bus.handle_timeout(100) < 0 && !g_stop) {
        spdlog::error("LCM handle failed");
        return 1;
      }
    }
    spdlog::info("motion_planning_server: {} decode failures", bus.total_decode_failures());
    return 0;
  }, &binder);
}
