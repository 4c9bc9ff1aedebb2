// explore_eval: the figures of a closed-loop exploration run from its LCM log: explored share of
// the world's reachable free space (final SLAM_MAP against the ground truth .map, flooded from the
// start), final distance to home (TRUE_POSE), time taken; writes
// report.json and map.png (final map, driven path) to --out. Exit 0 when the run COMPLETED and
// met the targets, 1 when it did not, 2 on unusable input.
#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/cli.hpp"
#include "common/map_file.hpp"
#include "evaluation/closed_loop_eval.hpp"
#include "evaluation/run_picture.hpp"

using namespace botlab;
using namespace botlab::evaluation;

namespace {

nlohmann::json pose_json(const std::optional<Pose2D>& p) {
  if (!p) return nullptr;
  return {{"x", p->x}, {"y", p->y}, {"theta", p->theta}};
}

}  // namespace

int main(int argc, char** argv) {
  botlab::cli::App app{"explore_eval: explored share, distance to home and time of a closed-loop exploration log"};
  std::string log_path, truth_path, out_dir;
  Targets targets;
  int stride = 10;
  app.add_option("--log", log_path, "the run's LCM log (TRUE_POSE, SLAM_MAP, SLAM_POSE, EXPLORATION_STATUS)")->required();
  app.add_option("--truth", truth_path, "ground-truth .map of the world (walls > 0, free < 0)")->required();
  app.add_option("--out", out_dir, "write report.json and map.png here")->required();
  app.add_option("--min-explored", targets.min_explored_share, "target explored share of reachable free space")
      ->check(botlab::cli::Range(0.0, 1.0));
  app.add_option("--max-home-distance", targets.max_home_distance, "target final distance to home (m)")
      ->check(botlab::cli::NonNegativeNumber);
  app.add_option("--path-stride", stride, "keep every n-th pose for the picture")->check(botlab::cli::PositiveNumber);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;

  RunSummary run;
  OccupancyGrid truth;
  RunEvaluation ev;
  bool truncated = false;
  try {
    truth = load_map_file(truth_path);
    run = summarize_log(log_path, &truncated, stride);
    ev = evaluate_run(run, truth, targets);
  } catch (const std::exception& e) {
    fmt::print(stderr, "explore_eval: {}\n", e.what());
    return 2;
  }

  nlohmann::json j;
  j["log"] = log_path;
  j["truth"] = truth_path;
  j["log_truncated"] = truncated;
  j["events"] = run.events;
  j["channels"] = run.channel_counts;
  j["decode_failures"] = run.decode_failures;
  j["completed"] = ev.completed;
  j["failed"] = ev.failed;
  j["last_state"] = run.last_state;
  j["explored_share"] = ev.coverage.explored_share;
  j["observed_share"] = ev.coverage.observed_share;
  j["reachable_cells"] = ev.coverage.reachable_cells;
  j["explored_cells"] = ev.coverage.explored_cells;
  j["reachable_area_m2"] = ev.coverage.reachable_area_m2;
  j["home_distance_m"] = ev.home_distance ? nlohmann::json(*ev.home_distance) : nlohmann::json(nullptr);
  j["home_distance_at_completed_m"] =
      ev.home_distance_at_completed ? nlohmann::json(*ev.home_distance_at_completed) : nlohmann::json(nullptr);
  j["slam_error_at_end_m"] = ev.slam_error_at_end ? nlohmann::json(*ev.slam_error_at_end) : nlohmann::json(nullptr);
  j["home"] = pose_json(ev.home);
  j["final_true_pose"] = pose_json(ev.final_true_pose);
  j["exploring_to_completed_s"] = ev.exploring_s;
  j["start_to_completed_s"] = ev.total_s;
  j["log_duration_s"] = static_cast<double>(run.last_event_us - run.first_event_us) * 1e-6;
  j["driven_distance_m"] = ev.driven_distance;
  j["paths_sent"] = run.paths_sent;
  j["paths_confirmed"] = run.paths_confirmed;
  j["slam_maps"] = run.slam_maps;
  j["targets"] = {{"min_explored_share", targets.min_explored_share},
                  {"max_home_distance_m", targets.max_home_distance}};
  j["explored_ok"] = ev.explored_ok;
  j["home_ok"] = ev.home_ok;
  j["passed"] = ev.passed();

  try {
    std::filesystem::create_directories(out_dir);
    const std::filesystem::path out(out_dir);
    save_run_picture(run, ev, (out / "map.png").string());
    save_map_file((out / "final_map.map").string(), *run.final_map);
    std::ofstream(out / "report.json") << j.dump(2) << "\n";
  } catch (const std::exception& e) {
    fmt::print(stderr, "explore_eval: {}\n", e.what());
    return 2;
  }

  fmt::print("explore_eval: {} | explored {:.1f} % of {:.2f} m2 reachable free space (observed {:.1f} %) | "
             "home distance {} | exploring -> completed {:.1f} s (start -> completed {:.1f} s) | driven {:.1f} m | {}\n",
             ev.completed ? "COMPLETED" : (ev.failed ? "FAILED" : "NOT COMPLETED"), 100.0 * ev.coverage.explored_share,
             ev.coverage.reachable_area_m2, 100.0 * ev.coverage.observed_share,
             ev.home_distance ? fmt::format("{:.3f} m", *ev.home_distance) : std::string("?"), ev.exploring_s, ev.total_s,
             ev.driven_distance, ev.passed() ? "targets met" : "targets NOT met");
  return ev.passed() ? 0 : 1;
}
