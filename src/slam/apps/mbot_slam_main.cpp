// mbot_slam: particle-filter SLAM as an LCM process (docs/protocol.md §5 flags and modes), or, with
// --replay LOG, deterministic offline processing of an LCM log as fast as the machine allows.
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <optional>

#include "common/cli.hpp"
#include "common/map_file.hpp"
#include "common/params.hpp"
#include "common/robot_model.hpp"
#include "common/run_main.hpp"
#include "slam/live.hpp"
#include "slam/replay.hpp"

namespace {

using namespace botlab;
using namespace botlab::slam;

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

struct Options {
  bool mapping_only = false, action_only = false, localization_only = false;
  std::string initial_pose_text;
  std::optional<int> num_particles, hit_odds, miss_odds;
  LiveOptions live;      // what the live process uses (the replay shares some of it)
  ReplayOptions replay;  // --replay LOG and the options only a replay uses
};

Mode mode_of(const Options& o) {
  if (o.mapping_only) return Mode::kMappingOnly;
  if (o.action_only) return Mode::kActionOnly;
  if (o.localization_only) return Mode::kLocalizationOnly;
  return Mode::kFullSlam;
}

}  // namespace

int main(int argc, char** argv) {
  botlab::cli::App app{"mbot_slam: particle-filter SLAM (live on LCM, or --replay LOG)"};
  Options o;
  SlamParams params;
  // The lidar mount comes from the robot model (urdf/mbot_classic.urdf); the config file or the
  // flags override it (e.g. for datasets recorded with another robot).
  try {
    const RobotModel& robot = default_robot_model();
    params.lidar_offset_x = robot.lidar_mount.x;
    params.lidar_offset_y = robot.lidar_mount.y;
    params.lidar_offset_yaw = robot.lidar_mount.theta;
  } catch (const RobotModelError& e) {
    spdlog::error("mbot_slam: {}", e.what());
    return 2;
  }
  botlab::params::Binder binder(app);
  binder.bind("slam", params);
  add_lcm_url_option(app, o.live.lcm_url);
  auto* mo = app.add_flag("--mapping-only", o.mapping_only, "map with poses from SLAM_POSE (or TRUE_POSE) of the log/bus");
  auto* ao = app.add_flag("--action-only", o.action_only, "particles follow odometry only (no sensor model)");
  auto* lo = app.add_flag("--localization-only", o.localization_only, "localize on --map FILE, do not map");
  mo->excludes(ao)->excludes(lo);
  ao->excludes(lo);
  app.add_option("--map", o.live.map_file, "a .map file to localize on (or to continue SLAM on)");
  app.add_option("--num-particles", o.num_particles, "number of particles (default 1000)");
  app.add_option("--hit-odds", o.hit_odds, "log-odds added where a ray ends (default 3)");
  app.add_option("--miss-odds", o.miss_odds, "log-odds removed along a ray (default 2)");
  app.add_flag("--random-initial-pos", o.live.random_initial_pos, "relocalize: start with particles over the map's free space");
  app.add_flag("--listen-for-mode", o.live.listen_for_mode, "stay idle until MBOT_SYSTEM_RESET sets a mode");
  app.add_option("--replay", o.replay.log, "process this LCM log offline, deterministically, as fast as possible");
  app.add_option("--output-dir", o.replay.output_dir, "replay output directory (map.map, map.png, trajectory.tum, report.json)");
  app.add_option("--initial-pose", o.initial_pose_text, "initial pose 'x,y,theta' (default: the odometry pose at the first scan)");
  app.add_flag("--initial-pose-from-truth", o.replay.initial_pose_from_truth, "replay: start at TRUE_POSE at the first scan");
  app.add_option("--pose-channel", o.live.pose_channel, "mapping-only pose source: SLAM_POSE, TRUE_POSE or auto");
  app.add_option("--save-map", o.live.save_map, "live: save the map here on exit");
  app.add_option("--state-dir", o.live.state_dir,
                 "live: checkpoint map and pose here (atomically) and resume from it after a restart (kill -9)");
  app.add_option("--checkpoint-period", o.live.checkpoint_period_s, "live: seconds between checkpoints")
      ->check(botlab::cli::Range(0.1, 3600.0));
  app.add_option("--relocalization-output", o.live.relocalization_file, "text file for the relocalized pose");
  app.add_flag("--relocalize-on-reset", o.live.relocalize_on_reset,
               "an MBOT_SYSTEM_RESET to localization_only without retain_pose relocalizes globally on the map "
               "(the map file given, or the map built so far) instead of starting at the odometry pose");
  app.add_flag("--continue-in-slam", o.live.continue_in_slam, "after relocalization switch to full SLAM (default: localization)");
  app.add_option("--particles-every", o.replay.particles_every, "replay: keep the particles every n-th update (particles.txt)");
  app.add_option("--skip-seconds", o.replay.skip_seconds, "replay: ignore the first S seconds of the log")->check(botlab::cli::NonNegativeNumber);
  app.add_flag("--quiet", o.replay.quiet, "no progress or summary output");
  // mbot_slam's contract: bad input (parameters, a map file, a log) exits 2, as a bad flag does.
  return run_main(app, argc, argv, "mbot_slam", [&] {
    try {
      if (o.num_particles) params.filter.num_particles = *o.num_particles;
      if (o.hit_odds) params.mapping.hit_odds = *o.hit_odds;
      if (o.miss_odds) params.mapping.miss_odds = *o.miss_odds;
      validate(params);
      std::optional<OccupancyGrid> map;
      if (!o.live.map_file.empty()) map = load_map_file(o.live.map_file);
      if (o.localization_only && !map && !o.live.listen_for_mode) {
        spdlog::error("mbot_slam: --localization-only needs --map FILE");
        return 2;
      }
      if (o.live.random_initial_pos && !map) {
        spdlog::error("mbot_slam: --random-initial-pos needs --map FILE");
        return 2;
      }
      std::optional<Pose2D> initial_pose;
      if (!o.initial_pose_text.empty()) initial_pose = parse_pose(o.initial_pose_text);
      if (!o.replay.log.empty()) {
        ReplayOptions r = o.replay;  // and what live and replay share
        r.mode = mode_of(o);
        r.pose_channel = o.live.pose_channel;
        r.initial_pose = initial_pose;
        r.random_initial_pos = o.live.random_initial_pos;
        r.continue_in_slam = o.live.continue_in_slam;
        r.relocalization_file = o.live.relocalization_file;
        return replay_log(r, params, map);
      }
      LiveOptions live = o.live;
      live.mode = mode_of(o);
      live.initial_pose = initial_pose;
      std::signal(SIGINT, on_signal);
      std::signal(SIGTERM, on_signal);
      return run_live(live, params, map, g_stop);
    } catch (const std::exception& e) {
      spdlog::error("mbot_slam: {}", e.what());
      return 2;
    }
  }, &binder);
}
