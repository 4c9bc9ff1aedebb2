// slam_eval: accuracy of a SLAM run. Pose error against TRUE_POSE of a log (or a reference TUM
// file) at matching times, the Kümmerle relation error given a relations file, map quality
// against a ground-truth .map, raw odometry's figures beside the estimate's, and pictures
// reproducing the report's Figs. 4-6 plus error over time.
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/channels.hpp"
#include "common/cli.hpp"
#include "common/conversions.hpp"
#include "common/grid_crop.hpp"
#include "common/grid_image.hpp"
#include "common/lcm_log.hpp"
#include "common/map_file.hpp"
#include "common/run_main.hpp"
#include "slam/evaluation.hpp"

namespace {
using namespace botlab;
using namespace botlab::slam;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<StampedPose> channel_poses(const std::vector<LogEvent>& events, const char* channel) {
  std::vector<StampedPose> out;
  for (const auto& ev : events) {
    if (ev.channel != channel) continue;
    auto m = ev.decode<mbot_lcm_msgs::pose2D_t>();
    if (!m || !std::isfinite(m->x) || !std::isfinite(m->y) || !std::isfinite(m->theta)) continue;
    if (!out.empty() && m->utime <= out.back().utime) continue;
    out.push_back(stamped(*m));
  }
  return out;
}

nlohmann::json stats_json(const ErrorStats& s, double scale = 1.0) {
  return {{"count", s.count}, {"rms", s.rms * scale}, {"mean", s.mean * scale}, {"max", s.max * scale}, {"std", s.stddev * scale}};
}

constexpr double kDeg = 180.0 / M_PI;
}  // namespace

int main(int argc, char** argv) {
  botlab::cli::App app{"slam_eval: SLAM accuracy (pose error, relation error, map quality) and pictures"};
  std::string log_path, estimate_path, reference_path, relations_path, map_path, truth_map_path, particles_path, out_dir;
  std::string align = "first";
  double max_gap = 0.2;
  double relation_tolerance = 1e-5;
  app.add_option("--log", log_path, "LCM log with TRUE_POSE (reference) and MBOT_ODOMETRY (baseline)");
  app.add_option("--estimate", estimate_path, "estimated trajectory (TUM: t x y z qx qy qz qw)")->required();
  app.add_option("--reference", reference_path, "reference trajectory (TUM) instead of the log's TRUE_POSE");
  app.add_option("--relations", relations_path, "Kümmerle relations file (t1 t2 x y z roll pitch yaw)");
  app.add_option("--map", map_path, "estimated map (.map)");
  app.add_option("--truth-map", truth_map_path, "ground-truth map (.map)");
  app.add_option("--particles", particles_path, "particles.txt from mbot_slam --particles-every (Fig. 5)");
  app.add_option("--output-dir", out_dir, "write eval.json and the pictures here");
  app.add_option("--align", align,
                 "first: move the estimate so its first matched pose equals the reference; ls: rigid least-squares "
                 "fit of the positions; none")
      ->check(botlab::cli::IsMember({"first", "ls", "none"}));
  app.add_option("--relation-tolerance", relation_tolerance, "a relation end matches an estimate within this time (s)");
  app.add_option("--max-gap", max_gap, "largest reference gap to interpolate across (s)");
  return run_main(app, argc, argv, "slam_eval", [&] {
    int bad = 0;
    const auto estimate_raw = parse_tum(read_text(estimate_path), &bad);
    if (estimate_raw.empty()) throw std::runtime_error("'" + estimate_path + "' holds no poses");
    std::vector<StampedPose> reference, odometry;
    if (!log_path.empty()) {
      bool truncated = false;
      const auto events = read_log(log_path, &truncated);
      reference = channel_poses(events, channels::kTruePose);
      odometry = channel_poses(events, channels::kOdometry);
      if (truncated) spdlog::warn("slam_eval: {} is truncated; using the complete events", log_path);
    }
    if (!reference_path.empty()) reference = parse_tum(read_text(reference_path));
    const auto gap = static_cast<int64_t>(max_gap * 1e6);
    nlohmann::json j;
    j["estimate"] = estimate_path;
    j["estimate_malformed_lines"] = bad;
    auto align_to_reference = [&](const std::vector<StampedPose>& traj) {
      if (align == "first") return align_first_pose(traj, reference, gap);
      if (align == "ls") return align_least_squares(traj, reference, gap);
      return traj;
    };
    auto evaluate = [&](const std::vector<StampedPose>& traj, const char* name) {
      nlohmann::json r;
      const auto aligned = align_to_reference(traj);
      const auto e = pose_error(aligned, reference, gap);
      r["translation_m"] = stats_json(e.translation);
      r["rotation_deg"] = stats_json(e.rotation, kDeg);
      r["unmatched"] = e.unmatched;
      std::printf("%-10s pose error vs reference (%d matched): translation RMS %.4f m, mean %.4f, max %.4f; rotation RMS %.3f deg, mean %.3f, max %.3f\n",
                  name, e.translation.count, e.translation.rms, e.translation.mean, e.translation.max, e.rotation.rms * kDeg,
                  e.rotation.mean * kDeg, e.rotation.max * kDeg);
      return std::make_pair(r, e);
    };
    PoseErrorReport est_err, odo_err;
    std::vector<StampedPose> est_aligned = estimate_raw, odo_aligned;
    if (!reference.empty()) {
      auto [r, e] = evaluate(estimate_raw, "estimate");
      j["pose_error"] = r;
      est_err = e;
      est_aligned = align_to_reference(estimate_raw);
      if (!odometry.empty()) {
        auto [ro, eo] = evaluate(odometry, "odometry");
        j["odometry_pose_error"] = ro;
        odo_err = eo;
        odo_aligned = align == "ls" ? align_least_squares(odometry, reference, gap) : align_first_pose(odometry, reference, gap);
      }
    }
    if (!relations_path.empty()) {
      int rbad = 0;
      const auto relations = parse_relations(read_text(relations_path), &rbad);
      auto rel = [&](const std::vector<StampedPose>& traj, const char* name) {
        const auto r = relation_error(traj, relations, relation_tolerance);
        std::printf("%-10s relation error (%d of %zu relations): translation %.4f +- %.4f m, rotation %.3f +- %.3f deg\n", name,
                    r.used, relations.size(), r.translation.mean, r.translation.stddev, r.rotation.mean * kDeg,
                    r.rotation.stddev * kDeg);
        return nlohmann::json{{"used", r.used},
                              {"skipped", r.skipped},
                              {"translation_m", stats_json(r.translation)},
                              {"rotation_deg", stats_json(r.rotation, kDeg)}};
      };
      j["relation_error"] = rel(estimate_raw, "estimate");
      if (!odometry.empty()) j["odometry_relation_error"] = rel(odometry, "odometry");
      if (!reference.empty()) j["reference_relation_error"] = rel(reference, "reference");
      j["relations_malformed_lines"] = rbad;
    }
    std::optional<OccupancyGrid> map;
    std::optional<OccupancyGrid> shown;
    if (!map_path.empty()) {
      map = load_map_file(map_path);
      shown = crop_to_observed(*map);
    }
    if (map && !truth_map_path.empty()) {
      const OccupancyGrid truth = load_map_file(truth_map_path);
      const MapQuality q = map_quality(*map, truth);
      std::printf("map quality: occupied precision %.4f, recall %.4f (1-cell tolerance), free-space agreement %.4f\n", q.precision,
                  q.recall, q.free_agreement);
      j["map_quality"] = {{"precision", q.precision},
                          {"recall", q.recall},
                          {"free_agreement", q.free_agreement},
                          {"estimated_occupied", q.estimated_occupied},
                          {"true_observable", q.true_observable},
                          {"compared_free", q.compared_free}};
    }
    if (!out_dir.empty()) {
      namespace fs = std::filesystem;
      fs::create_directories(out_dir);
      const fs::path out(out_dir);
      auto xy = [](const std::vector<StampedPose>& t) {
        std::vector<Point2> p;
        for (const auto& s : t) p.push_back({s.pose.x, s.pose.y});
        return p;
      };
      if (map) {  // Fig. 4: the map (with the SLAM path)
        const int scale = shown->width() > 1200 ? 1 : 2;
        viz::GridImage fig4(*shown, scale);
        fig4.draw_path(xy(estimate_raw), viz::kBlue, 1);
        fig4.save((out / "fig4_map.png").string());
        if (!particles_path.empty()) {  // Fig. 5: particles along the path
          viz::GridImage fig5(*shown, scale);
          std::istringstream in(read_text(particles_path));
          std::string line;
          std::vector<Point2> pts;
          while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#') continue;
            long long t;
            double x, y, th, w;
            if (std::sscanf(line.c_str(), "%lld %lf %lf %lf %lf", &t, &x, &y, &th, &w) == 5) pts.push_back({x, y});
          }
          fig5.draw_path(xy(estimate_raw), viz::kBlue, 1);
          fig5.draw_points(pts, viz::kRed, 1);
          fig5.save((out / "fig5_particles.png").string());
        }
      }
      if (!reference.empty()) {  // Fig. 6: estimate vs truth, and the errors over time
        viz::LinePlot fig6("SLAM pose vs reference", "x (m)", "y (m)");
        fig6.set_equal_aspect(true);
        auto series = [](const std::vector<StampedPose>& t, bool xs) {
          std::vector<double> v;
          for (const auto& s : t) v.push_back(xs ? s.pose.x : s.pose.y);
          return v;
        };
        fig6.add_series("reference", series(reference, true), series(reference, false), viz::kOrange);
        fig6.add_series("SLAM", series(est_aligned, true), series(est_aligned, false), viz::kBlue);
        if (!odo_aligned.empty()) fig6.add_series("odometry", series(odo_aligned, true), series(odo_aligned, false), viz::kGreen);
        fig6.save((out / "fig6_estimate_vs_truth.png").string());
        auto rel_times = [](const std::vector<double>& t) {
          std::vector<double> v;
          for (double x : t) v.push_back(x - (t.empty() ? 0.0 : t.front()));
          return v;
        };
        viz::LinePlot err("Translation error over time", "t (s)", "error (m)");
        err.add_series("SLAM", rel_times(est_err.times), est_err.translation_errors, viz::kBlue);
        viz::LinePlot rot("Rotation error over time", "t (s)", "error (deg)");
        std::vector<double> deg;
        for (double r : est_err.rotation_errors) deg.push_back(r * kDeg);
        rot.add_series("SLAM", rel_times(est_err.times), deg, viz::kBlue);
        err.save((out / "error_translation.png").string());
        rot.save((out / "error_rotation.png").string());
      }
      std::ofstream(out / "eval.json") << j.dump(2) << "\n";
    }
    return 0;
  });
}
