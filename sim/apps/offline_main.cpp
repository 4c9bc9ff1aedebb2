// sim_offline: one offline run with any world, path, seeds and parameters, written to an LCM log
// with its ground-truth map beside it (make_logs writes the fixed, committed ones).
//   sim_offline --out run.lcm --path square --loops 2 --sim.world data/botlab_maps/drive_square_10mx10m_5cm.map
//   sim_offline --out maze.lcm --path maze --sim.maze.seed 9 --lidar.full_rays true --duration 30
#include <filesystem>
#include <spdlog/spdlog.h>

#include "common/cli.hpp"
#include "common/params.hpp"
#include "common/run_main.hpp"
#include "motion/paths.hpp"
#include "sim/scenarios.hpp"

int main(int argc, char** argv) {
  using namespace botlab;
  botlab::cli::App app{"sim_offline: a deterministic offline simulation run written to an LCM log"};
  std::string out, path_kind = "none";
  int loops = 1;
  double duration_s = 60.0, side = 1.0;
  bool all_channels = false;
  app.add_option("--out", out, "log file to write (<stem>.map and .png beside it)")->required();
  app.add_option("--path", path_kind, "none (stand still), square, or maze (the sim.maze circuit)")
      ->check(botlab::cli::IsMember({"none", "square", "maze"}));
  app.add_option("--loops", loops, "times around the square or the circuit")->check(botlab::cli::Range(1, 1000));
  app.add_option("--side", side, "square side (m)")->check(botlab::cli::Range(0.1, 100.0));
  app.add_option("--duration", duration_s, "longest simulated time (s); a path run ends 1 s after its end")
      ->check(botlab::cli::Range(0.1, 36000.0));
  app.add_flag("--all-channels", all_channels, "also log CONTROLLER_PATH and MSG_CONFIRM");
  sim::Scenario s;
  params::Binder binder(app);
  binder.bind("sim", s.sim, "sim.");
  binder.bind("lidar", s.lidar, "lidar.");
  binder.bind("motion", s.motion, "motion.");
  return run_main(app, argc, argv, "sim_offline", [&] {
    if (!binder.apply()) return 0;
    s.name = out;
    s.world = sim::world_from_params(s.sim);
    s.run.duration_s = duration_s;
    if (!all_channels) s.run.channels = sim::log_channels();
    if (path_kind == "square") {
      s.run.make_path = [side, loops](const Pose2D& odom) { return motion::square_path(odom, side, loops); };
    } else if (path_kind == "maze") {
      const std::vector<Point2> circuit = sim::Maze::generate(s.sim.maze).circuit();
      std::vector<Point2> waypoints;
      for (int k = 0; k < loops; ++k) waypoints.insert(waypoints.end(), circuit.begin() + 1, circuit.end());
      s.run.make_path = [waypoints](const Pose2D& odom) { return motion::waypoint_path(odom, waypoints); };
    }
    std::string stem = out;
    if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".lcm") == 0) stem.resize(stem.size() - 4);
    const sim::OfflineResult r = sim::write_scenario_log(s, out, stem);
    spdlog::info("{}: {:.1f} s simulated, {:.2f} MB, path done: {}, collisions: {}", out, r.sim_seconds,
                 static_cast<double>(std::filesystem::file_size(out)) / 1e6, r.path_done, r.collisions);
    for (const auto& [channel, n] : r.messages) {
      spdlog::info("  {:<16} {:>7} messages {:>7.1f} Hz", channel, n, static_cast<double>(n) / r.sim_seconds);
    }
    return 0;
  });
}
