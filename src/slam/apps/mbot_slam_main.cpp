// mbot_slam: particle-filter SLAM as an LCM process (docs/protocol.md §5 flags and modes), or, with
// --replay LOG, deterministic offline processing of an LCM log as fast as the machine allows.
#include <mbot_lcm_msgs/mbot_slam_reset_t.hpp>
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/particles_t.hpp>
#include <mbot_lcm_msgs/slam_status_t.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "common/channels.hpp"
#include "common/cli.hpp"
#include "common/conversions.hpp"
#include "common/grid_crop.hpp"
#include "common/lcm_bus.hpp"
#include "common/map_file.hpp"
#include "common/params.hpp"
#include "common/robot_model.hpp"
#include "common/time.hpp"
#include "slam/checkpoint.hpp"
#include "slam/replay.hpp"
#include "slam/slam_node.hpp"
#include "slam/slam_runner.hpp"

namespace {

using namespace botlab;
using namespace botlab::slam;

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

struct Options {
  bool mapping_only = false, action_only = false, localization_only = false;
  bool random_initial_pos = false, listen_for_mode = false;
  std::string map_file, lcm_url, save_map, pose_channel = "auto";
  std::string initial_pose_text, relocalization_file, state_dir;
  double checkpoint_period = 2.0;
  bool continue_in_slam = false, relocalize_on_reset = false;
  std::optional<int> num_particles, hit_odds, miss_odds;
  ReplayOptions replay;  // --replay LOG and the options only a replay uses
};

Mode mode_of(const Options& o) {
  if (o.mapping_only) return Mode::kMappingOnly;
  if (o.action_only) return Mode::kActionOnly;
  if (o.localization_only) return Mode::kLocalizationOnly;
  return Mode::kFullSlam;
}

Pose2D parse_pose(const std::string& text) {
  std::istringstream in(text);
  Pose2D p;
  char sep;
  if (!(in >> p.x)) throw std::invalid_argument("--initial-pose: expected 'x,y,theta', got '" + text + "'");
  if (in.peek() == ',') in >> sep;
  if (!(in >> p.y)) throw std::invalid_argument("--initial-pose: expected 'x,y,theta', got '" + text + "'");
  if (in.peek() == ',') in >> sep;
  if (!(in >> p.theta)) throw std::invalid_argument("--initial-pose: expected 'x,y,theta', got '" + text + "'");
  return p;
}

void configure(SlamSystem& slam, const Options& o, const std::optional<OccupancyGrid>& map) {
  if (map) slam.set_map(*map);
  if (!o.initial_pose_text.empty()) slam.set_initial_pose(parse_pose(o.initial_pose_text));
  if (o.random_initial_pos) slam.request_relocalization();
}

// ---------------------------------------------------------------------------------------------
int run_live(const Options& o, const SlamParams& params, std::optional<OccupancyGrid> map) {
  LcmBus bus(resolve_lcm_url(o.lcm_url));
  SlamNodeOptions no;
  no.relocalize_on_reset = o.relocalize_on_reset;
  no.continue_in_slam = o.continue_in_slam;
  no.checkpoints = !o.state_dir.empty();
  no.checkpoint_period_s = o.checkpoint_period;
  no.map_path = o.map_file;
  const Mode mode = o.listen_for_mode ? Mode::kIdle : mode_of(o);
  SlamNode node(params, mode, no, map);
  configure(node.runner().slam(), o, map);
  // A checkpoint of an earlier run (killed): continue on its map, in its frame.
  if (!o.state_dir.empty() && (mode == Mode::kFullSlam || mode == Mode::kLocalizationOnly)) {
    try {
      if (auto ck = load_checkpoint(o.state_dir)) {
        if (mode == Mode::kFullSlam) node.runner().slam().set_map(ck->map);
        node.runner().slam().resume_from(ck->pose.pose, ck->odometry);
        spdlog::info("mbot_slam: resuming from {} at ({:.3f}, {:.3f}, {:.3f})", checkpoint_path(o.state_dir),
                     ck->pose.pose.x, ck->pose.pose.y, ck->pose.pose.theta);
      }
    } catch (const std::exception& e) {
      spdlog::warn("mbot_slam: ignoring the checkpoint: {}", e.what());
    }
  }
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kOdometry, [&](const mbot_lcm_msgs::pose2D_t& m) { node.on_odometry(m, now_utime()); });
  bus.subscribe<mbot_lcm_msgs::lidar_t>(channels::kLidar, [&](const mbot_lcm_msgs::lidar_t& m) { node.on_lidar(m, now_utime()); });
  const std::string pose_channel = o.pose_channel == "auto" ? channels::kSlamPose : o.pose_channel;
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(pose_channel, [&](const mbot_lcm_msgs::pose2D_t& m) { node.on_mapping_pose(m, now_utime()); });
  bus.subscribe<mbot_lcm_msgs::mbot_slam_reset_t>(channels::kSystemReset, [&](const mbot_lcm_msgs::mbot_slam_reset_t& m) {
    std::optional<OccupancyGrid> new_map;
    std::string error;
    if (!m.slam_map_location.empty() && mode_from_code(m.slam_mode) != Mode::kInvalid) {
      try {
        new_map = load_map_file(m.slam_map_location);
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    node.on_reset(m, new_map ? &*new_map : nullptr, error);
  });
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  spdlog::info("mbot_slam: {} on {}", mode_name(node.slam().mode()), resolve_lcm_url(o.lcm_url));
  while (!g_stop) {
    bus.handle_timeout(100);
    node.tick(now_utime());
    SlamNodeOutput out = node.take_output();
    for (const auto& p : out.poses) bus.publish(channels::kSlamPose, p);
    for (const auto& p : out.particles) bus.publish(channels::kSlamParticles, p);
    if (out.status) bus.publish(channels::kSlamStatus, *out.status);
    if (out.map) bus.publish(channels::kSlamMap, *out.map);
    for (const std::string& line : out.log) spdlog::info("mbot_slam: {}", line);
    if (out.relocalized) {
      write_relocalized_pose(o.relocalization_file.empty() ? "relocalized_pose.txt" : o.relocalization_file, *out.relocalized);
    }
    if (out.checkpoint_due) {
      try {
        const SlamSystem& s = node.slam();
        save_checkpoint(o.state_dir, {s.pose(), s.odometry_at_pose().pose, s.map()});
      } catch (const std::exception& e) {
        spdlog::error("mbot_slam: checkpoint failed: {}", e.what());
      }
    }
  }
  if (!o.save_map.empty()) {
    save_map_file(o.save_map, crop_to_observed(node.slam().map(), 4));
    spdlog::info("mbot_slam: saved the map to {}", o.save_map);
  } else {
    spdlog::info("mbot_slam: map not saved (--save-map FILE saves it on exit)");
  }
  return 0;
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
  add_lcm_url_option(app, o.lcm_url);
  auto* mo = app.add_flag("--mapping-only", o.mapping_only, "map with poses from SLAM_POSE (or TRUE_POSE) of the log/bus");
  auto* ao = app.add_flag("--action-only", o.action_only, "particles follow odometry only (no sensor model)");
  auto* lo = app.add_flag("--localization-only", o.localization_only, "localize on --map FILE, do not map");
  mo->excludes(ao)->excludes(lo);
  ao->excludes(lo);
  app.add_option("--map", o.map_file, "a .map file to localize on (or to continue SLAM on)");
  app.add_option("--num-particles", o.num_particles, "number of particles (default 1000)");
  app.add_option("--hit-odds", o.hit_odds, "log-odds added where a ray ends (default 3)");
  app.add_option("--miss-odds", o.miss_odds, "log-odds removed along a ray (default 2)");
  app.add_flag("--random-initial-pos", o.random_initial_pos, "relocalize: start with particles over the map's free space");
  app.add_flag("--listen-for-mode", o.listen_for_mode, "stay idle until MBOT_SYSTEM_RESET sets a mode");
  app.add_option("--replay", o.replay.log, "process this LCM log offline, deterministically, as fast as possible");
  app.add_option("--output-dir", o.replay.output_dir, "replay output directory (map.map, map.png, trajectory.tum, report.json)");
  app.add_option("--initial-pose", o.initial_pose_text, "initial pose 'x,y,theta' (default: the odometry pose at the first scan)");
  app.add_flag("--initial-pose-from-truth", o.replay.initial_pose_from_truth, "replay: start at TRUE_POSE at the first scan");
  app.add_option("--pose-channel", o.pose_channel, "mapping-only pose source: SLAM_POSE, TRUE_POSE or auto");
  app.add_option("--save-map", o.save_map, "live: save the map here on exit");
  app.add_option("--state-dir", o.state_dir,
                 "live: checkpoint map and pose here (atomically) and resume from it after a restart (kill -9)");
  app.add_option("--checkpoint-period", o.checkpoint_period, "live: seconds between checkpoints")
      ->check(botlab::cli::Range(0.1, 3600.0));
  app.add_option("--relocalization-output", o.relocalization_file, "text file for the relocalized pose");
  app.add_flag("--relocalize-on-reset", o.relocalize_on_reset,
               "an MBOT_SYSTEM_RESET to localization_only without retain_pose relocalizes globally on the map "
               "(the map file given, or the map built so far) instead of starting at the odometry pose");
  app.add_flag("--continue-in-slam", o.continue_in_slam, "after relocalization switch to full SLAM (default: localization)");
  app.add_option("--particles-every", o.replay.particles_every, "replay: keep the particles every n-th update (particles.txt)");
  app.add_option("--skip-seconds", o.replay.skip_seconds, "replay: ignore the first S seconds of the log")->check(botlab::cli::NonNegativeNumber);
  app.add_flag("--quiet", o.replay.quiet, "no progress or summary output");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  try {
    if (!binder.apply()) return 0;
  } catch (const std::exception& e) {
    spdlog::error("mbot_slam: {}", e.what());
    return 2;
  }
  if (o.num_particles) params.filter.num_particles = *o.num_particles;
  if (o.hit_odds) params.mapping.hit_odds = *o.hit_odds;
  if (o.miss_odds) params.mapping.miss_odds = *o.miss_odds;
  try {
    validate(params);
    std::optional<OccupancyGrid> map;
    if (!o.map_file.empty()) map = load_map_file(o.map_file);
    if (o.localization_only && !map && !o.listen_for_mode) {
      spdlog::error("mbot_slam: --localization-only needs --map FILE");
      return 2;
    }
    if (o.random_initial_pos && !map) {
      spdlog::error("mbot_slam: --random-initial-pos needs --map FILE");
      return 2;
    }
    if (!o.replay.log.empty()) {
      // What live and replay share.
      ReplayOptions r = o.replay;
      r.mode = mode_of(o);
      r.pose_channel = o.pose_channel;
      if (!o.initial_pose_text.empty()) r.initial_pose = parse_pose(o.initial_pose_text);
      r.random_initial_pos = o.random_initial_pos;
      r.continue_in_slam = o.continue_in_slam;
      r.relocalization_file = o.relocalization_file;
      return replay_log(r, params, map);
    }
    return run_live(o, params, map);
  } catch (const std::exception& e) {
    spdlog::error("mbot_slam: {}", e.what());
    return 2;
  }
}
