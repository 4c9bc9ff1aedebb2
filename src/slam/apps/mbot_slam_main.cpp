// mbot_slam: particle-filter SLAM as an LCM process (docs/protocol.md §5 flags and modes), or, with
// --replay LOG, deterministic offline processing of an LCM log as fast as the machine allows.
#include <mbot_lcm_msgs/mbot_slam_reset_t.hpp>
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/particles_t.hpp>
#include <mbot_lcm_msgs/slam_status_t.hpp>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <sstream>

#include "common/channels.hpp"
#include "common/cli.hpp"
#include "common/conversions.hpp"
#include "common/grid_image.hpp"
#include "common/lcm_bus.hpp"
#include "common/lcm_log.hpp"
#include "common/map_file.hpp"
#include "common/params.hpp"
#include "common/pose_buffer.hpp"
#include "common/robot_model.hpp"
#include "common/time.hpp"
#include "slam/checkpoint.hpp"
#include "slam/evaluation.hpp"
#include "common/grid_crop.hpp"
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
  std::string map_file, replay_log, output_dir = "out/slam", lcm_url, save_map, pose_channel = "auto";
  std::string initial_pose_text, relocalization_file, state_dir;
  double checkpoint_period = 2.0;
  bool initial_pose_from_truth = false, continue_in_slam = false, quiet = false, relocalize_on_reset = false;
  int particles_every = 0;
  double skip_seconds = 0.0;
  std::optional<int> num_particles, hit_odds, miss_odds;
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

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void write_relocalization(const std::string& path, const RelocalizationResult& r) {
  if (path.empty() || !r.converged) return;
  char line[200];
  std::snprintf(line, sizeof line, "%.6f %.6f %.6f %.6f\n", r.utime * 1e-6, r.pose.x, r.pose.y, r.pose.theta);
  write_text(path, line);
}

void configure(SlamSystem& slam, const Options& o, const std::optional<OccupancyGrid>& map) {
  if (map) slam.set_map(*map);
  if (!o.initial_pose_text.empty()) slam.set_initial_pose(parse_pose(o.initial_pose_text));
  if (o.random_initial_pos) slam.request_relocalization();
}

// ---------------------------------------------------------------------------------------------
int run_replay(const Options& o, const SlamParams& params, const std::optional<OccupancyGrid>& map) {
  namespace fs = std::filesystem;
  // Pass 1: which channels exist, and ground truth for the initial pose.
  std::map<std::string, int64_t> channel_counts;
  std::vector<StampedPose> truth;
  int64_t first_lidar = -1, last_time = 0, first_time = -1;
  {
    LogReader reader(o.replay_log);
    while (auto ev = reader.next()) {
      ++channel_counts[ev->channel];
      if (first_time < 0) first_time = ev->timestamp;
      last_time = ev->timestamp;
      if (ev->channel == channels::kTruePose) {
        if (auto m = ev->decode<mbot_lcm_msgs::pose2D_t>()) {
          if (truth.empty() || m->utime > truth.back().utime) truth.push_back(stamped(*m));
        }
      } else if (ev->channel == channels::kLidar && first_lidar < 0 &&
                 ev->timestamp >= first_time + static_cast<int64_t>(o.skip_seconds * 1e6)) {
        if (auto m = ev->decode<mbot_lcm_msgs::lidar_t>()) first_lidar = scan_from_lcm(*m).end_time();
      }
    }
  }
  const Mode mode = mode_of(o);
  if (channel_counts[channels::kLidar] == 0) {
    std::fprintf(stderr, "mbot_slam: %s has no %s messages: nothing to do\n", o.replay_log.c_str(), channels::kLidar);
    return 2;
  }
  std::string pose_channel = o.pose_channel;
  if (mode == Mode::kMappingOnly) {
    if (pose_channel == "auto") pose_channel = channel_counts[channels::kSlamPose] > 0 ? channels::kSlamPose : channels::kTruePose;
    if (channel_counts[pose_channel] == 0) {
      std::fprintf(stderr, "mbot_slam: --mapping-only needs poses, but %s has no %s messages\n", o.replay_log.c_str(),
                   pose_channel.c_str());
      return 2;
    }
  } else if (channel_counts[channels::kOdometry] == 0) {
    std::fprintf(stderr, "mbot_slam: %s has no %s messages: %s needs odometry\n", o.replay_log.c_str(),
                 channels::kOdometry, mode_name(mode));
    return 2;
  }

  SlamRunner runner(params, mode);
  runner.snapshot_every = o.particles_every;
  configure(runner.slam(), o, map);
  if (o.initial_pose_from_truth) {
    if (truth.empty()) {
      std::fprintf(stderr, "mbot_slam: --initial-pose-from-truth: the log has no %s\n", channels::kTruePose);
      return 2;
    }
    const auto p = PoseBuffer::from(truth).between(first_lidar);
    runner.slam().set_initial_pose(p ? *p : truth.front().pose);
  }
  bool switched = false;
  runner.on_update = [&](const SlamSystem& s) {
    if (!switched && s.relocalization().converged) {
      switched = true;
      write_relocalization(o.relocalization_file, s.relocalization());
      if (o.continue_in_slam) runner.slam().reset(Mode::kFullSlam, true);
    }
  };

  // Pass 2: the replay itself.
  std::map<std::string, int64_t> decode_failures;
  const bool tty = isatty(STDERR_FILENO) != 0 && !o.quiet;
  LogReader reader(o.replay_log);
  Stopwatch wall;
  int64_t events = 0;
  int last_percent = -1;
  const int64_t start_at = first_time + static_cast<int64_t>(o.skip_seconds * 1e6);
  while (auto ev = reader.next()) {
    ++events;
    if (ev->timestamp < start_at) continue;
    const std::string& ch = ev->channel;
    if (ch == channels::kLidar) {
      auto m = ev->decode<mbot_lcm_msgs::lidar_t>();
      if (!m) {
        ++decode_failures[ch];
        continue;
      }
      runner.on_lidar(*m, ev->timestamp);
    } else if (ch == channels::kOdometry && mode != Mode::kMappingOnly) {
      auto m = ev->decode<mbot_lcm_msgs::pose2D_t>();
      if (!m) {
        ++decode_failures[ch];
        continue;
      }
      runner.on_odometry(*m, ev->timestamp);
    } else if (mode == Mode::kMappingOnly && ch == pose_channel) {
      auto m = ev->decode<mbot_lcm_msgs::pose2D_t>();
      if (!m) {
        ++decode_failures[ch];
        continue;
      }
      runner.on_external_pose(*m, ev->timestamp);
    }
    if (tty && (events & 255) == 0) {
      const int percent = static_cast<int>(100.0 * reader.position() / std::max<int64_t>(1, reader.file_size()));
      if (percent != last_percent) {
        last_percent = percent;
        std::fprintf(stderr, "\r[%-50s] %3d%%", std::string(static_cast<size_t>(percent / 2), '#').c_str(), percent);
      }
    }
  }
  runner.flush();
  const double wall_s = wall.elapsed_seconds();
  if (tty) std::fprintf(stderr, "\r[%-50s] 100%%\n", std::string(50, '#').c_str());

  fs::create_directories(o.output_dir);
  const fs::path out(o.output_dir);
  const SlamSystem& slam = runner.slam();
  const OccupancyGrid known = crop_to_observed(slam.map(), 4);  // .map export: known space only
  save_map_file((out / "map.map").string(), known);
  {
    const OccupancyGrid& shown = known;
    viz::GridImage img(shown, shown.width() > 1200 ? 1 : 2);
    std::vector<Point2> path;
    for (const auto& p : runner.trajectory()) path.push_back({p.pose.x, p.pose.y});
    img.draw_path(path, viz::kBlue, 1);
    img.save((out / "map.png").string());
  }
  write_text(out / "trajectory.tum", to_tum(runner.trajectory()));
  // The pose graph's nodes at their final, optimised poses (what the map was last drawn from).
  if (slam.scan_graph().size() > 0) write_text(out / "graph_trajectory.tum", to_tum(slam.scan_graph().trajectory()));
  if (!runner.snapshots().empty()) {
    std::ostringstream ps;
    ps << "# utime x y theta weight\n";
    for (const auto& snap : runner.snapshots()) {
      for (const auto& p : snap.particles) ps << snap.utime << ' ' << p.pose.x << ' ' << p.pose.y << ' ' << p.pose.theta << ' ' << p.weight << '\n';
    }
    write_text(out / "particles.txt", ps.str());
  }
  write_relocalization(o.relocalization_file.empty() ? (out / "relocalized_pose.txt").string() : o.relocalization_file,
                       slam.relocalization());

  const auto& times = runner.update_seconds();
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  const double mean = times.empty() ? 0.0 : std::accumulate(times.begin(), times.end(), 0.0) / times.size();
  const auto& c = slam.counters();
  const double log_s = (last_time - first_time) * 1e-6;
  nlohmann::json j;
  j["log"] = o.replay_log;
  j["mode"] = mode_name(mode);
  j["num_particles"] = params.filter.num_particles;
  j["updates"] = c.updates;
  j["filter_updates"] = c.filter_updates;
  j["scans"] = c.scans;
  j["update_time_s"] = {{"mean", mean},
                        {"median", sorted.empty() ? 0.0 : sorted[sorted.size() / 2]},
                        {"p95", sorted.empty() ? 0.0 : sorted[std::min(sorted.size() - 1, sorted.size() * 95 / 100)]},
                        {"max", sorted.empty() ? 0.0 : sorted.back()}};
  j["log_duration_s"] = log_s;
  j["wall_time_s"] = wall_s;
  j["speed_vs_real_time"] = wall_s > 0 ? log_s / wall_s : 0.0;
  nlohmann::json dropped;
  dropped["decode_failures"] = decode_failures;
  dropped["scans_without_pose"] = c.skipped_no_pose;
  dropped["scans_out_of_order"] = c.skipped_out_of_order;
  dropped["scans_empty_or_malformed"] = c.skipped_empty;
  dropped["scans_with_bad_ray_times"] = runner.bad_ray_times();
  dropped["odometry_rejected"] = c.odometry_rejected;
  dropped["poses_rejected"] = c.poses_rejected;
  dropped["invalid_rays"] = c.invalid_rays;
  dropped["scans_forced_before_odometry"] = runner.scans_forced;
  dropped["log_truncated"] = reader.truncated();
  j["dropped"] = dropped;
  j["reinvigorations"] = c.reinvigorations;
  j["map"] = {{"width", slam.map().width()},
              {"height", slam.map().height()},
              {"origin", {slam.map().origin_x(), slam.map().origin_y()}},
              {"meters_per_cell", slam.map().meters_per_cell()},
              {"growths", c.map_growths},
              {"clipped_scans", c.clipped_scans}};
  if (params.scan_match.odometry || params.scan_match.proposal) {
    j["scan_match"] = {{"matched", c.scan_matched}, {"degenerate", c.scan_match_degenerate}, {"rejected", c.scan_match_rejected}};
  }
  if (params.pose_graph.enabled) {
    const ScanGraphCounters& g = slam.scan_graph().counters();
    j["pose_graph"] = {{"nodes", g.nodes},
                       {"chain_matched", g.chain_matched},
                       {"chain_unmatched", g.chain_unmatched},
                       {"loop_searches", g.loop_searches},
                       {"loop_tries", g.loop_tries},
                       {"loop_closures", g.loop_closures},
                       {"optimisations", g.optimisations},
                       {"redraws", g.rerenders},
                       {"seconds", {{"chain", g.chain_seconds}, {"loop", g.loop_seconds}, {"optimise", g.optimise_seconds}}}};
  }
  j["channels"] = channel_counts;
  if (o.random_initial_pos) {
    const auto& r = slam.relocalization();
    j["relocalization"] = {{"converged", r.converged},
                           {"updates", r.updates},
                           {"seconds_of_log", r.converged ? (r.utime - r.started) * 1e-6 : -1.0},
                           {"utime", r.utime},
                           {"pose", {r.pose.x, r.pose.y, r.pose.theta}}};
    // Ground truth at the moment of convergence, when the log has it.
    if (const auto t = r.converged ? PoseBuffer::from(truth).between(r.utime) : std::nullopt) {
      j["relocalization"]["truth"] = {t->x, t->y, t->theta};
      j["relocalization"]["error_m"] = distance(*t, r.pose);
      j["relocalization"]["error_deg"] = std::abs(angle_diff(t->theta, r.pose.theta)) * 180.0 / M_PI;
    }
  }
  write_text(out / "report.json", j.dump(2) + "\n");
  if (!o.quiet) {
    std::printf("mbot_slam replay: %s, %s, %lld updates, %.2f ms per update (mean), %.1fx real time\n",
                o.replay_log.c_str(), mode_name(mode), static_cast<long long>(c.updates), mean * 1e3,
                wall_s > 0 ? log_s / wall_s : 0.0);
    std::printf("  wrote %s/{map.map,map.png,trajectory.tum,report.json}\n", o.output_dir.c_str());
  }
  return 0;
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
        std::fprintf(stderr, "mbot_slam: resuming from %s at (%.3f, %.3f, %.3f)\n", checkpoint_path(o.state_dir).c_str(),
                     ck->pose.pose.x, ck->pose.pose.y, ck->pose.pose.theta);
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mbot_slam: ignoring the checkpoint: %s\n", e.what());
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
  std::fprintf(stderr, "mbot_slam: %s on %s\n", mode_name(node.slam().mode()), resolve_lcm_url(o.lcm_url).c_str());
  while (!g_stop) {
    bus.handle_timeout(100);
    node.tick(now_utime());
    SlamNodeOutput out = node.take_output();
    for (const auto& p : out.poses) bus.publish(channels::kSlamPose, p);
    for (const auto& p : out.particles) bus.publish(channels::kSlamParticles, p);
    if (out.status) bus.publish(channels::kSlamStatus, *out.status);
    if (out.map) bus.publish(channels::kSlamMap, *out.map);
    for (const std::string& line : out.log) std::fprintf(stderr, "mbot_slam: %s\n", line.c_str());
    if (out.relocalized) {
      write_relocalization(o.relocalization_file.empty() ? "relocalized_pose.txt" : o.relocalization_file, *out.relocalized);
    }
    if (out.checkpoint_due) {
      try {
        const SlamSystem& s = node.slam();
        save_checkpoint(o.state_dir, {s.pose(), s.odometry_at_pose().pose, s.map()});
      } catch (const std::exception& e) {
        std::fprintf(stderr, "mbot_slam: checkpoint failed: %s\n", e.what());
      }
    }
  }
  if (!o.save_map.empty()) {
    save_map_file(o.save_map, crop_to_observed(node.slam().map(), 4));
    std::fprintf(stderr, "mbot_slam: saved the map to %s\n", o.save_map.c_str());
  } else {
    std::fprintf(stderr, "mbot_slam: map not saved (--save-map FILE saves it on exit)\n");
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
    std::fprintf(stderr, "mbot_slam: %s\n", e.what());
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
  app.add_option("--replay", o.replay_log, "process this LCM log offline, deterministically, as fast as possible");
  app.add_option("--output-dir", o.output_dir, "replay output directory (map.map, map.png, trajectory.tum, report.json)");
  app.add_option("--initial-pose", o.initial_pose_text, "initial pose 'x,y,theta' (default 0,0,0)");
  app.add_flag("--initial-pose-from-truth", o.initial_pose_from_truth, "replay: start at TRUE_POSE at the first scan");
  app.add_option("--pose-channel", o.pose_channel, "mapping-only pose source: SLAM_POSE, TRUE_POSE or auto");
  app.add_option("--save-map", o.save_map, "live: save the map here on exit");
  app.add_option("--state-dir", o.state_dir,
                 "live: checkpoint map and pose here (atomically) and resume from it after a restart (kill -9)");
  app.add_option("--checkpoint-period", o.checkpoint_period, "live: seconds between checkpoints")
      ->check(botlab::cli::Range(0.1, 3600.0));
  app.add_option("--relocalization-output", o.relocalization_file, "text file for the relocalized pose");
  app.add_flag("--relocalize-on-reset", o.relocalize_on_reset,
               "an MBOT_SYSTEM_RESET to localization_only without retain_pose relocalizes globally on the map "
               "(the map file given, or the map built so far) instead of starting at the origin");
  app.add_flag("--continue-in-slam", o.continue_in_slam, "after relocalization switch to full SLAM (default: localization)");
  app.add_option("--particles-every", o.particles_every, "replay: keep the particles every n-th update (particles.txt)");
  app.add_option("--skip-seconds", o.skip_seconds, "replay: ignore the first S seconds of the log")->check(botlab::cli::NonNegativeNumber);
  app.add_flag("--quiet", o.quiet, "no progress or summary output");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  try {
    if (!binder.apply()) return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mbot_slam: %s\n", e.what());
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
      std::fprintf(stderr, "mbot_slam: --localization-only needs --map FILE\n");
      return 2;
    }
    if (o.random_initial_pos && !map) {
      std::fprintf(stderr, "mbot_slam: --random-initial-pos needs --map FILE\n");
      return 2;
    }
    if (!o.replay_log.empty()) return run_replay(o, params, map);
    return run_live(o, params, map);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mbot_slam: %s\n", e.what());
    return 2;
  }
}
