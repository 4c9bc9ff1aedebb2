#include "slam/replay.hpp"

#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "common/channels.hpp"
#include "common/conversions.hpp"
#include "common/grid_crop.hpp"
#include "common/grid_image.hpp"
#include "common/lcm_log.hpp"
#include "common/map_file.hpp"
#include "common/pose_buffer.hpp"
#include "common/time.hpp"
#include "slam/evaluation.hpp"
#include "slam/slam_runner.hpp"

namespace botlab::slam {
namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}


/// Pass 2: every event through the runner; decode failures counted per channel.
struct Pass {
  std::map<std::string, int64_t> decode_failures;
  bool truncated = false;
  double wall_s = 0.0;
};

Pass run_pass(const ReplayOptions& o, const LogSurvey& survey, const std::string& pose_channel, SlamRunner& runner) {
  Pass pass;
  const bool tty = isatty(STDERR_FILENO) != 0 && !o.quiet;
  LogReader reader(o.log);
  Stopwatch wall;
  int64_t events = 0;
  int last_percent = -1;
  const int64_t start_at = survey.first_time + static_cast<int64_t>(o.skip_seconds * 1e6);
  while (auto ev = reader.next()) {
    ++events;
    if (ev->timestamp < start_at) continue;
    const std::string& ch = ev->channel;
    if (ch == channels::kLidar) {
      if (auto m = ev->decode<mbot_lcm_msgs::lidar_t>()) {
        runner.on_lidar(*m, ev->timestamp);
      } else {
        ++pass.decode_failures[ch];
      }
    } else if (ch == channels::kOdometry && o.mode != Mode::kMappingOnly) {
      if (auto m = ev->decode<mbot_lcm_msgs::pose2D_t>()) {
        runner.on_odometry(*m, ev->timestamp);
      } else {
        ++pass.decode_failures[ch];
      }
    } else if (o.mode == Mode::kMappingOnly && ch == pose_channel) {
      if (auto m = ev->decode<mbot_lcm_msgs::pose2D_t>()) {
        runner.on_external_pose(*m, ev->timestamp);
      } else {
        ++pass.decode_failures[ch];
      }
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
  pass.wall_s = wall.elapsed_seconds();
  pass.truncated = reader.truncated();
  if (tty) std::fprintf(stderr, "\r[%-50s] 100%%\n", std::string(50, '#').c_str());
  return pass;
}

nlohmann::json report(const ReplayOptions& o, const SlamParams& params, const LogSurvey& survey, const Pass& pass,
                      const SlamRunner& runner) {
  const SlamSystem& slam = runner.slam();
  const auto& times = runner.update_seconds();
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  const double mean = times.empty() ? 0.0 : std::accumulate(times.begin(), times.end(), 0.0) / static_cast<double>(times.size());
  const auto& c = slam.counters();
  const double log_s = (survey.last_time - survey.first_time) * 1e-6;
  nlohmann::json j;
  j["log"] = o.log;
  j["mode"] = mode_name(o.mode);
  j["num_particles"] = params.filter.num_particles;
  j["updates"] = c.updates;
  j["filter_updates"] = c.filter_updates;
  j["scans"] = c.scans;
  j["update_time_s"] = {{"mean", mean},
                        {"median", sorted.empty() ? 0.0 : sorted[sorted.size() / 2]},
                        {"p95", sorted.empty() ? 0.0 : sorted[std::min(sorted.size() - 1, sorted.size() * 95 / 100)]},
                        {"max", sorted.empty() ? 0.0 : sorted.back()}};
  j["log_duration_s"] = log_s;
  j["wall_time_s"] = pass.wall_s;
  j["speed_vs_real_time"] = pass.wall_s > 0 ? log_s / pass.wall_s : 0.0;
  nlohmann::json dropped;
  dropped["decode_failures"] = pass.decode_failures;
  dropped["scans_without_pose"] = c.skipped_no_pose;
  dropped["scans_out_of_order"] = c.skipped_out_of_order;
  dropped["scans_empty_or_malformed"] = c.skipped_empty;
  dropped["scans_with_bad_ray_times"] = runner.bad_ray_times();
  dropped["odometry_rejected"] = c.odometry_rejected;
  dropped["poses_rejected"] = c.poses_rejected;
  dropped["invalid_rays"] = c.invalid_rays;
  dropped["scans_forced_before_odometry"] = runner.scans_forced;
  dropped["log_truncated"] = pass.truncated;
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
  j["channels"] = survey.channel_counts;
  if (o.random_initial_pos) {
    const auto& r = slam.relocalization();
    j["relocalization"] = {{"converged", r.converged},
                           {"updates", r.updates},
                           {"seconds_of_log", r.converged ? (r.utime - r.started) * 1e-6 : -1.0},
                           {"utime", r.utime},
                           {"pose", {r.pose.x, r.pose.y, r.pose.theta}}};
    // Ground truth at the moment of convergence, when the log has it.
    if (const auto t = r.converged ? PoseBuffer::from(survey.truth).between(r.utime) : std::nullopt) {
      j["relocalization"]["truth"] = {t->x, t->y, t->theta};
      j["relocalization"]["error_m"] = distance(*t, r.pose);
      j["relocalization"]["error_deg"] = std::abs(angle_diff(t->theta, r.pose.theta)) * 180.0 / M_PI;
    }
  }
  return j;
}

void write_outputs(const ReplayOptions& o, const SlamRunner& runner, const nlohmann::json& j) {
  fs::create_directories(o.output_dir);
  const fs::path out(o.output_dir);
  const SlamSystem& slam = runner.slam();
  const OccupancyGrid known = crop_to_observed(slam.map(), 4);  // .map export: known space only
  save_map_file((out / "map.map").string(), known);
  {
    viz::GridImage img(known, known.width() > 1200 ? 1 : 2);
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
  write_relocalized_pose(o.relocalization_file.empty() ? (out / "relocalized_pose.txt").string() : o.relocalization_file,
                       slam.relocalization());
  write_text(out / "report.json", j.dump(2) + "\n");
}

}  // namespace

void write_relocalized_pose(const std::string& path, const RelocalizationResult& r) {
  if (path.empty() || !r.converged) return;
  char line[200];
  std::snprintf(line, sizeof line, "%.6f %.6f %.6f %.6f\n", r.utime * 1e-6, r.pose.x, r.pose.y, r.pose.theta);
  write_text(path, line);
}

LogSurvey survey_log(const std::string& path, double skip_seconds) {
  LogSurvey s;
  LogReader reader(path);
  while (auto ev = reader.next()) {
    ++s.channel_counts[ev->channel];
    if (s.first_time < 0) s.first_time = ev->timestamp;
    s.last_time = ev->timestamp;
    if (ev->channel == channels::kTruePose) {
      if (auto m = ev->decode<mbot_lcm_msgs::pose2D_t>()) {
        if (s.truth.empty() || m->utime > s.truth.back().utime) s.truth.push_back(stamped(*m));
      }
    } else if (ev->channel == channels::kLidar && s.first_lidar < 0 &&
               ev->timestamp >= s.first_time + static_cast<int64_t>(skip_seconds * 1e6)) {
      if (auto m = ev->decode<mbot_lcm_msgs::lidar_t>()) s.first_lidar = scan_from_lcm(*m).end_time();
    }
  }
  return s;
}

int replay_log(const ReplayOptions& o, const SlamParams& params, const std::optional<OccupancyGrid>& map) {
  LogSurvey survey = survey_log(o.log, o.skip_seconds);
  auto count = [&](const std::string& ch) {
    const auto it = survey.channel_counts.find(ch);
    return it == survey.channel_counts.end() ? int64_t{0} : it->second;
  };
  if (count(channels::kLidar) == 0) {
    spdlog::error("mbot_slam: {} has no {} messages: nothing to do", o.log, channels::kLidar);
    return 2;
  }
  std::string pose_channel = o.pose_channel;
  if (o.mode == Mode::kMappingOnly) {
    if (pose_channel == "auto") pose_channel = count(channels::kSlamPose) > 0 ? channels::kSlamPose : channels::kTruePose;
    if (count(pose_channel) == 0) {
      spdlog::error("mbot_slam: --mapping-only needs poses, but {} has no {} messages", o.log, pose_channel);
      return 2;
    }
  } else if (count(channels::kOdometry) == 0) {
    spdlog::error("mbot_slam: {} has no {} messages: {} needs odometry", o.log, channels::kOdometry, mode_name(o.mode));
    return 2;
  }

  SlamRunner runner(params, o.mode);
  runner.snapshot_every = o.particles_every;
  if (map) runner.slam().set_map(*map);
  if (o.initial_pose) runner.slam().set_initial_pose(*o.initial_pose);
  if (o.random_initial_pos) runner.slam().request_relocalization();
  if (o.initial_pose_from_truth) {
    if (survey.truth.empty()) {
      spdlog::error("mbot_slam: --initial-pose-from-truth: the log has no {}", channels::kTruePose);
      return 2;
    }
    const auto p = PoseBuffer::from(survey.truth).between(survey.first_lidar);
    runner.slam().set_initial_pose(p ? *p : survey.truth.front().pose);
  }
  bool switched = false;
  runner.on_update = [&](const SlamSystem& s) {
    if (!switched && s.relocalization().converged) {
      switched = true;
      write_relocalized_pose(o.relocalization_file, s.relocalization());
      if (o.continue_in_slam) runner.slam().reset(Mode::kFullSlam, true);
    }
  };
  const Pass pass = run_pass(o, survey, pose_channel, runner);
  const nlohmann::json j = report(o, params, survey, pass, runner);
  write_outputs(o, runner, j);
  if (!o.quiet) {
    const double log_s = (survey.last_time - survey.first_time) * 1e-6;
    std::printf("mbot_slam replay: %s, %s, %lld updates, %.2f ms per update (mean), %.1fx real time\n", o.log.c_str(),
                mode_name(o.mode), static_cast<long long>(runner.slam().counters().updates),
                j["update_time_s"]["mean"].get<double>() * 1e3, pass.wall_s > 0 ? log_s / pass.wall_s : 0.0);
    std::printf("  wrote %s/{map.map,map.png,trajectory.tum,report.json}\n", o.output_dir.c_str());
  }
  return 0;
}

}  // namespace botlab::slam
