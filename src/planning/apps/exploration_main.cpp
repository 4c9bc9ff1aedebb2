// exploration: the frontier exploration state machine wired to LCM. In: SLAM_MAP, SLAM_POSE,
// MSG_CONFIRM (confirmations of CONTROLLER_PATH). Out: CONTROLLER_PATH, EXPLORATION_STATUS.
// Exits 0 after COMPLETED, 1 after FAILED (unless --keep-running).
#include <mbot_lcm_msgs/exploration_status_t.hpp>
#include <mbot_lcm_msgs/mbot_message_received_t.hpp>
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <optional>

#include "common/channels.hpp"
#include "common/cli.hpp"
#include "common/lcm_bus.hpp"
#include "common/map_file.hpp"
#include "common/params.hpp"
#include "common/run_main.hpp"
#include "common/time.hpp"
#include "planning/exploration.hpp"
#include "planning/path_message.hpp"

using namespace botlab;
using namespace botlab::planning;

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  botlab::cli::App app{"Frontier exploration: explore, return home, report EXPLORATION_STATUS"};
  std::string url_flag;
  bool keep_running = false;
  double rate_hz = 10.0;
  add_lcm_url_option(app, url_flag);
  app.add_flag("--keep-running", keep_running, "keep running (and reporting) after COMPLETED or FAILED");
  bool return_home = false;
  double home_x = 0.0, home_y = 0.0, home_theta = 0.0;
  app.add_flag("--return-home", return_home,
               "do not explore: drive home (--home-x/-y/-theta, default the SLAM origin) and report COMPLETED there");
  app.add_option("--home-x", home_x, "--return-home: home x (m, SLAM frame)");
  app.add_option("--home-y", home_y, "--return-home: home y (m)");
  app.add_option("--home-theta", home_theta, "--return-home: home heading (rad)");
  app.add_option("--rate", rate_hz, "state machine updates per second")->check(botlab::cli::Range(1.0, 1000.0));
  ExplorationParams params;
  SearchParams search;
  params::Binder binder(app);
  binder.bind("exploration", params);
  binder.bind("planning", search, "planning.");  // flags --planning.<key> (keys overlap)
  return run_main(app, argc, argv, "exploration", [&] {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const std::string url = resolve_lcm_url(url_flag);
    LcmBus bus(url);
    ExplorationStateMachine machine(params, search);
    if (return_home) machine.return_home_to(Pose2D{home_x, home_y, home_theta});
    std::optional<mbot_lcm_msgs::occupancy_grid_t> pending_map;
    ExplorationInput input;
    bus.subscribe<mbot_lcm_msgs::occupancy_grid_t>(channels::kSlamMap,
                                                   [&](const mbot_lcm_msgs::occupancy_grid_t& m) { pending_map = m; });
    int64_t bad_poses = 0;
    bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kSlamPose, [&](const mbot_lcm_msgs::pose2D_t& p) {
      if (search.plausible.pose(p.x, p.y, p.theta)) {
        input.pose = from_lcm(p);
      } else if (++bad_poses % 100 == 1) {
        spdlog::warn("dropped a non-finite or implausible SLAM_POSE ({} so far)", bad_poses);
      }
    });
    bus.subscribe<mbot_lcm_msgs::mbot_message_received_t>(
        channels::kMessageConfirm, [&](const mbot_lcm_msgs::mbot_message_received_t& m) {
          if (m.channel == channels::kControllerPath) {
            input.confirmations.push_back(m.creation_time);
          }
        });
    spdlog::info("exploration on {}", url);
    const int64_t period_us = static_cast<int64_t>(1e6 / rate_hz);
    int64_t next_update = monotonic_us();
    int64_t finished_at = -1;
    int64_t next_report = monotonic_us() + 5'000'000;
    OccupancyGrid map;
    int64_t bad_maps = 0;
    while (!g_stop) {
      const int64_t wait_ms = std::max<int64_t>(0, (next_update - monotonic_us()) / 1000);
      if (bus.handle_timeout(static_cast<int>(wait_ms)) < 0 && !g_stop) {
        spdlog::error("LCM handle failed");
        return 1;
      }
      if (monotonic_us() < next_update) {
        continue;
      }
      next_update += period_us;
      input.map = nullptr;
      if (pending_map) {
        try {
          map = from_lcm(*pending_map);
          input.map = &map;
        } catch (const std::exception& e) {
          spdlog::warn("dropped a malformed SLAM_MAP ({} so far): {}", ++bad_maps, e.what());
        }
        pending_map.reset();
      }
      input.now_us = now_utime();
      const ExplorationOutput out = machine.update(input);
      if (monotonic_us() >= next_report) {
        // For the user every 5 s: how much of the world the map knows, and what is left.
        next_report = monotonic_us() + 5'000'000;
        int64_t free_cells = 0, known_cells = 0;
        for (const int8_t c : map.cells()) {
          known_cells += c != 0 ? 1 : 0;
          free_cells += c < 0 ? 1 : 0;
        }
        const double cell_area = map.empty() ? 0.0 : map.meters_per_cell() * map.meters_per_cell();
        spdlog::info("exploration: {} | map knows {:.2f} m2 ({:.2f} m2 free, {:.1f} % of its grid) | {} frontiers | {} targets "
                     "visited",
                     to_string(machine.state()), static_cast<double>(known_cells) * cell_area,
                     static_cast<double>(free_cells) * cell_area,
                     map.empty() ? 0.0 : 100.0 * static_cast<double>(known_cells) / static_cast<double>(map.num_cells()),
                     machine.last_frontiers().size(), machine.targets_visited());
      }
      input.pose.reset();
      input.confirmations.clear();
      for (const std::string& line : out.log) {
        if (machine.state() == ExplorationState::kFailed) {
          spdlog::error("{}", line);
        } else {
          spdlog::info("{}", line);
        }
      }
      if (out.path) {
        bus.publish(channels::kControllerPath, to_path_message(out.path->poses, out.path->utime));
      }
      for (const ExplorationStatusUpdate& s : out.statuses) {
        mbot_lcm_msgs::exploration_status_t msg;
        msg.utime = s.utime;
        msg.state = static_cast<int8_t>(s.state);
        msg.status = static_cast<int8_t>(s.status);
        bus.publish(channels::kExplorationStatus, msg);
      }
      if (machine.finished() && !keep_running) {
        if (finished_at < 0) {
          finished_at = monotonic_us();
        } else if (monotonic_us() - finished_at > 1'000'000) {
          break;  // final statuses have gone out (and been repeated) for a second
        }
      }
    }
    if (machine.state() == ExplorationState::kFailed) {
      spdlog::error("exploration failed: {}", machine.failure_reason());
      if (!g_stop) return 1;  // stopped by SIGTERM / SIGINT: a normal exit
    }
    return 0;
  }, &binder);
}
