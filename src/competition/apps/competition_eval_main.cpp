// competition_eval: the score of a competition run (speed-run or maze-explorer) from its LCM log
// and the world's ground truth, judged from TRUE_POSE: writes score.json and map.png to --out.
// Speed run: the drive_maze circuit of the maze (--seed/--columns/--rows, as the simulator built
// it) driven --loops times. Maze explorer: exploration COMPLETED, the share of the reachable free
// space the final SLAM map explored, and the distance to home after exploring; then, when the
// simulator moved the robot (SIM_TELEPORT), the distance to home after the relocalized drive home.
// Both: SLAM error against
// TRUE_POSE throughout (max, RMS), map precision/recall, collisions (--collisions, counted by
// mbot_sim), the processes' exit statuses (--status name=code). Exit 0 when the task's targets
// were met, 1 when not, 2 on unusable input.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "common/cli.hpp"
#include "common/map_file.hpp"
#include "competition/score.hpp"
#include "evaluation/closed_loop_eval.hpp"
#include "evaluation/run_picture.hpp"
#include "sim/maze.hpp"
#include "slam/evaluation.hpp"

using namespace botlab;

namespace {

nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

}  // namespace

int main(int argc, char** argv) {
  botlab::cli::App app{"competition_eval: score.json and map.png of a speed-run or maze-explorer run"};
  std::string task, log_path, truth_path, out_dir;
  sim::MazeParams maze;
  int loops = 2;
  double waypoint_radius = 0.3;  // about half a tile: the robot went through the tile
  int64_t collisions = -1;
  std::vector<std::string> statuses;
  app.add_option("--task", task, "speed-run or maze-explorer")->required()->check(botlab::cli::IsMember({"speed-run", "maze-explorer"}));
  app.add_option("--log", log_path, "the run's LCM log")->required();
  app.add_option("--truth", truth_path, "ground-truth .map of the world")->required();
  app.add_option("--out", out_dir, "write score.json and map.png here")->required();
  int64_t seed = 1;
  app.add_option("--seed", seed, "the run's seed (score.json)");
  app.add_option("--maze-seed", maze.seed, "maze seed (the world's and the circuit's)");
  app.add_option("--columns", maze.columns, "maze tiles along x");
  app.add_option("--rows", maze.rows, "maze tiles along y");
  app.add_option("--openings", maze.extra_openings, "maze extra openings (sim.maze.extra_openings)");
  app.add_option("--loops", loops, "speed run: loops of the circuit")->check(botlab::cli::Range(1, 100));
  app.add_option("--waypoint-radius", waypoint_radius,
                 "speed run: a circuit waypoint (tile centre) counts as passed this near (m)");
  app.add_option("--collisions", collisions, "collisions counted by mbot_sim (-1 = unknown)");
  app.add_option("--status", statuses, "a process's exit status, name=code (repeatable)");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;

  evaluation::RunSummary run;
  OccupancyGrid truth;
  evaluation::RunEvaluation ev;
  bool truncated = false;
  try {
    truth = load_map_file(truth_path);
    run = evaluation::summarize_log(log_path, &truncated, 1);
    ev = evaluation::evaluate_run(run, truth);
  } catch (const std::exception& e) {
    fmt::print(stderr, "competition_eval: {}\n", e.what());
    return 2;
  }
  const Pose2D home = *ev.home;
  const Pose2D final_pose = *ev.final_true_pose;
  // Maze explorer with its second part: home after exploring is judged where the robot stood when
  // it was moved; home after relocalization at the end. SLAM is not judged while it relocalizes
  // (from the teleport until the drive home starts); its error when the drive starts is reported.
  const bool teleported = run.teleported();
  const Pose2D explored_end = teleported && run.true_before_teleport ? run.true_before_teleport->pose : final_pose;
  const competition::HomeError home_err = competition::home_error(explored_end, home);
  std::optional<competition::HomeError> reloc_err;
  if (teleported && run.reloc_completed_us >= 0) reloc_err = competition::home_error(final_pose, home);
  std::vector<StampedPose> judged_slam;
  std::optional<slam::PoseErrorReport> reloc_slam_err;
  for (const StampedPose& p : run.slam_path) {
    if (!run.relocalizing_at(p.utime)) judged_slam.push_back(p);
    if (teleported && run.reloc_returning_us >= 0 && p.utime >= run.reloc_returning_us && !reloc_slam_err) {
      reloc_slam_err = slam::pose_error(std::vector<StampedPose>{p}, run.true_path);
    }
  }
  const slam::PoseErrorReport slam_err = slam::pose_error(judged_slam, run.true_path);
  const slam::MapQuality mq = slam::map_quality(*run.final_map, truth);

  nlohmann::json j;
  j["task"] = task;
  j["seed"] = seed;
  j["maze_seed"] = maze.seed;
  j["columns"] = maze.columns;
  j["rows"] = maze.rows;
  bool completed = false;
  double duration = -1.0;
  std::vector<std::string> missed;  // targets not met
  const double max_slam = slam_err.translation.count > 0 ? slam_err.translation.max : -1.0;
  const double max_slam_deg = slam_err.rotation.count > 0 ? slam_err.rotation.max * 180.0 / std::numbers::pi : -1.0;
  if (task == "speed-run") {
    const sim::Maze m = sim::Maze::generate(maze);
    const competition::CircuitResult c = competition::circuit_loops(m.circuit(), loops, run.true_path, waypoint_radius);
    completed = c.loops_done == loops;
    duration = c.duration_s;
    j["loops"] = loops;
    j["loops_done"] = c.loops_done;
    j["waypoints_passed"] = c.waypoints_passed;
    j["waypoints_per_loop"] = m.circuit().size() - 1;
    if (!completed) j["next_waypoint"] = {c.next_waypoint.x, c.next_waypoint.y};
    j["loop_times_s"] = c.loop_times_s;
    if (!completed) missed.push_back("loops");
    if (!(duration >= 0.0 && duration <= 30.0 * loops)) missed.push_back("duration <= 30 s a loop");
  } else {
    completed = ev.completed && ev.coverage.explored_share >= 0.95 && home_err.distance_m <= 0.05 &&
                (!teleported || (reloc_err && reloc_err->distance_m <= 0.05));
    duration = teleported ? (run.reloc_completed_us >= 0
                                 ? static_cast<double>(run.reloc_completed_us - run.first_event_us) * 1e-6
                                 : -1.0)
                          : ev.total_s;
    j["loop_times_s"] = nlohmann::json::array();
    if (!completed) missed.push_back("completed");
    if (ev.coverage.explored_share < 0.98) missed.push_back("explored >= 98 %");
    if (home_err.distance_m > 0.03 || home_err.heading_deg > 5.0) missed.push_back("home within 3 cm / 5 deg");
    if (!teleported) {
      missed.push_back("relocalization run (the robot was not moved)");
    } else if (!reloc_err || reloc_err->distance_m > 0.03 || reloc_err->heading_deg > 5.0) {
      missed.push_back("home within 3 cm / 5 deg after relocalization");
    }
  }
  if (!(max_slam >= 0.0 && max_slam <= 0.03 && max_slam_deg <= 5.0)) missed.push_back("SLAM error <= 3 cm / 5 deg");
  if (mq.precision < 0.95 || mq.recall < 0.95) missed.push_back("map precision and recall >= 0.95");
  if (collisions != 0) missed.push_back("0 collisions");

  j["completed"] = completed;
  j["duration_s"] = duration;
  j["explored_fraction"] = ev.coverage.explored_share;
  j["map_precision"] = mq.precision;
  j["map_recall"] = mq.recall;
  j["home_error_m"] = home_err.distance_m;
  j["home_error_deg"] = home_err.heading_deg;
  j["reloc_home_error_m"] = reloc_err ? nlohmann::json(reloc_err->distance_m) : nlohmann::json(nullptr);
  j["reloc_home_error_deg"] = reloc_err ? nlohmann::json(reloc_err->heading_deg) : nlohmann::json(nullptr);
  if (task == "maze-explorer") {
    nlohmann::json r;
    r["teleported"] = teleported;
    if (run.teleport_target) r["teleported_to"] = {run.teleport_target->x, run.teleport_target->y, run.teleport_target->theta};
    r["relocalized_after_s"] = teleported && run.reloc_returning_us >= 0
                                   ? nlohmann::json(static_cast<double>(run.reloc_returning_us - run.teleported_us) * 1e-6)
                                   : nlohmann::json(nullptr);
    r["slam_error_when_driving_home_m"] =
        reloc_slam_err && reloc_slam_err->translation.count > 0 ? nlohmann::json(reloc_slam_err->translation.max) : nlohmann::json(nullptr);
    r["home_reached"] = teleported && run.reloc_completed_us >= 0;
    j["relocalization"] = r;
  }
  j["max_slam_error_m"] = max_slam;
  j["rms_slam_error_m"] = slam_err.translation.count > 0 ? slam_err.translation.rms : -1.0;
  j["max_slam_error_deg"] = max_slam_deg;
  j["slam_error_samples"] = slam_err.translation.count;
  j["collisions"] = collisions;
  j["exploration_completed"] = ev.completed;
  j["home_error_at_completed_m"] = opt(ev.home_distance_at_completed);
  j["driven_distance_m"] = ev.driven_distance;
  j["log_truncated"] = truncated;
  j["log_duration_s"] = static_cast<double>(run.last_event_us - run.first_event_us) * 1e-6;
  nlohmann::json exits = nlohmann::json::object();
  for (const std::string& s : statuses) {
    const auto eq = s.find('=');
    if (eq == std::string::npos) continue;
    try {
      exits[s.substr(0, eq)] = std::stoi(s.substr(eq + 1));
    } catch (const std::exception&) {
      exits[s.substr(0, eq)] = s.substr(eq + 1);
    }
  }
  j["exit_status"] = exits;
  j["targets_missed"] = missed;
  j["targets_met"] = missed.empty();

  try {
    std::filesystem::create_directories(out_dir);
    const std::filesystem::path out(out_dir);
    evaluation::save_run_picture(run, ev, (out / "map.png").string());
    std::ofstream(out / "score.json") << j.dump(2) << "\n";
  } catch (const std::exception& e) {
    fmt::print(stderr, "competition_eval: {}\n", e.what());
    return 2;
  }
  fmt::print("competition_eval: {} seed {} {}x{} | {} | {:.1f} s{} | explored {:.1f} % | map P {:.3f} R {:.3f} | "
             "home {:.3f} m {:.1f} deg{} | SLAM max {:.3f} m rms {:.3f} m | collisions {} | {}\n",
             task, seed, maze.columns, maze.rows, completed ? "completed" : "NOT completed", duration,
             task == "speed-run" ? fmt::format(" (loops {})", fmt::join(j["loop_times_s"].get<std::vector<double>>(), ", ")) : "",
             100.0 * ev.coverage.explored_share, mq.precision, mq.recall, home_err.distance_m, home_err.heading_deg,
             reloc_err ? fmt::format(", after relocalization {:.3f} m {:.1f} deg", reloc_err->distance_m, reloc_err->heading_deg)
                       : std::string(teleported ? ", relocalization: home not reached" : ""),
             max_slam, slam_err.translation.count > 0 ? slam_err.translation.rms : -1.0, collisions,
             missed.empty() ? "targets met" : "missed: " + fmt::format("{}", fmt::join(missed, "; ")));
  return missed.empty() ? 0 : 1;
}
