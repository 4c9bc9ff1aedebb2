// make_logs: regenerates the recorded logs from their fixed seeds (sim/scenarios.hpp):
// <out>/<name>.log plus the ground truth <out>/<name>.map and .png, and prints per channel the
// message count and rate.
#include <filesystem>
#include <spdlog/spdlog.h>

#include "common/cli.hpp"
#include "common/run_main.hpp"
#include "common/time.hpp"
#include "sim/scenarios.hpp"

int main(int argc, char** argv) {
  using namespace botlab;
  botlab::cli::App app{"make_logs: regenerate botlab's simulated LCM logs from fixed seeds"};
  std::string out_dir = "logs";
  std::vector<std::string> only;
  std::string data_dir = BOTLAB_DATA_DIR_DEFAULT;
  app.add_option("--out", out_dir, "output directory");
  app.add_option("--only", only, "scenario names (default: all)");
  app.add_option("--data-dir", data_dir, "the data directory (holds botlab_maps/)");
  return run_main(app, argc, argv, "make_logs", [&] {
    if (only.empty()) only = sim::scenario_names();
    std::filesystem::create_directories(out_dir);
    for (const std::string& name : only) {
      const sim::Scenario s = sim::make_scenario(name, data_dir);
      Stopwatch sw;
      const std::string stem = out_dir + "/" + name;
      const sim::OfflineResult r = sim::write_scenario_log(s, stem + ".log", stem);
      const double size_mb = static_cast<double>(std::filesystem::file_size(stem + ".log")) / 1e6;
      spdlog::info("{}: {:.1f} s simulated in {:.1f} s, {:.2f} MB, path done: {}{}, collisions: {}", name,
                   r.sim_seconds, sw.elapsed_seconds(), size_mb, r.path_done,
                   r.path_done ? fmt::format(" at {:.1f} s", r.path_done_at_s) : "", r.collisions);
      for (const auto& [channel, n] : r.messages) {
        spdlog::info("  {:<14} {:>7} messages {:>7.1f} Hz", channel, n, static_cast<double>(n) / r.sim_seconds);
      }
      spdlog::info("  final true pose ({:.3f}, {:.3f}, {:.3f}), odometry ({:.3f}, {:.3f}, {:.3f})", r.final_true_pose.x,
                   r.final_true_pose.y, r.final_true_pose.theta, r.final_odometry.x, r.final_odometry.y,
                   r.final_odometry.theta);
    }
    return 0;
  });
}
