// square_figures: the report's Figs. 2 and 3 from a drive-square log, and their figures.
#include <spdlog/spdlog.h>

#include "common/cli.hpp"
#include "common/run_main.hpp"
#include "sim/square_figures.hpp"

int main(int argc, char** argv) {
  using namespace botlab;
  botlab::cli::App app{"square_figures: Fig. 2 (pose trace) and Fig. 3 (speed) of a drive-square log"};
  std::string log_path, out = ".";
  double side = 1.0;
  app.add_option("--log", log_path, "drive_square log")->required();
  app.add_option("--out", out, "directory for fig2_square_pose.png and fig3_square_speed.png");
  app.add_option("--side", side, "square side (m)");
  return run_main(app, argc, argv, "square_figures", [&] {
    const sim::SquareTraces t = sim::read_square_traces(log_path);
    if (t.truncated) spdlog::warn("{}: the log ends mid-event; its incomplete tail was skipped", log_path);
    if (t.undecodable) spdlog::warn("{}: {} undecodable messages skipped", log_path, t.undecodable);
    if (t.truth.empty() || t.odometry.empty()) {
      spdlog::error("{}: needs TRUE_POSE and MBOT_ODOMETRY", log_path);
      return 1;
    }
    const Pose2D start = t.odometry.front().pose;
    const sim::SquareFigures f = sim::analyse_square(t, start, side);
    sim::plot_square_figures(t, start, side, out + "/fig2_square_pose.png", out + "/fig3_square_speed.png");
    fmt::print("loops: {}\n", f.loops);
    fmt::print("max distance between loops (TRUE_POSE): {:.3f} m ({:.3f} m away from the start corner)\n",
               f.max_loop_distance_true, f.max_loop_distance_true_steady);
    fmt::print("max distance between loops (MBOT_ODOMETRY): {:.3f} m\n", f.max_loop_distance_odometry);
    fmt::print("straight segments, MBOT_VEL vx: mean {:.4f} std {:.4f} min {:.4f} max {:.4f} m/s ({} samples)\n",
               f.speed_mean, f.speed_std, f.speed_min, f.speed_max, f.straight_samples);
    fmt::print("straight segments, true speed:  mean {:.4f} std {:.4f} min {:.4f} max {:.4f} m/s\n", f.true_speed_mean,
               f.true_speed_std, f.true_speed_min, f.true_speed_max);
    return 0;
  });
}
