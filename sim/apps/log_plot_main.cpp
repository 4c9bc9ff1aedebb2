// sim_log_plot: draws a log's TRUE_POSE (orange) and MBOT_ODOMETRY (red) traces and the last
// lidar scan (green, from the true pose) over a map, for checking simulated logs by eye.
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <cmath>
#include <spdlog/spdlog.h>

#include "common/channels.hpp"
#include "common/cli.hpp"
#include "common/conversions.hpp"
#include "common/grid_image.hpp"
#include "common/lcm_log.hpp"
#include "common/map_file.hpp"
#include "common/run_main.hpp"

int main(int argc, char** argv) {
  using namespace botlab;
  botlab::cli::App app{"sim_log_plot: TRUE_POSE and MBOT_ODOMETRY traces of a log over a map"};
  std::string log_path, map_path, out;
  int scale = 4;
  app.add_option("--log", log_path)->required();
  app.add_option("--map", map_path)->required();
  app.add_option("--out", out, "PNG to write")->required();
  app.add_option("--scale", scale, "pixels per cell");
  return run_main(app, argc, argv, "sim_log_plot", [&] {
    const OccupancyGrid grid = load_map_file(map_path);
    LogReader reader(log_path);
    std::vector<Point2> truth, odom, scan_points;
    int64_t undecodable = 0;
    Pose2D last_truth;
    while (auto ev = reader.next()) {
      if (ev->channel == channels::kTruePose || ev->channel == channels::kOdometry) {
        const auto p = ev->decode<mbot_lcm_msgs::pose2D_t>();
        if (!p) {
          ++undecodable;
          continue;
        }
        (ev->channel == channels::kTruePose ? truth : odom).push_back({p->x, p->y});
        if (ev->channel == channels::kTruePose) last_truth = from_lcm(*p);
      } else if (ev->channel == channels::kLidar) {
        const auto s = ev->decode<mbot_lcm_msgs::lidar_t>();
        if (!s) {
          ++undecodable;
          continue;
        }
        scan_points.clear();
        for (int i = 0; i < s->num_ranges; ++i) {
          if (s->ranges[i] <= 0.0f) continue;
          const double a = last_truth.theta + s->thetas[i];
          scan_points.push_back({last_truth.x + s->ranges[i] * std::cos(a), last_truth.y + s->ranges[i] * std::sin(a)});
        }
      }
    }
    viz::GridImage image(grid, scale);
    image.draw_points(scan_points, viz::kGreen, 1);
    image.draw_path(odom, viz::kRed, 1);
    image.draw_path(truth, viz::kOrange, 1);
    image.draw_pose(last_truth, viz::kBlue);
    image.save(out);
    spdlog::info("{} TRUE_POSE, {} MBOT_ODOMETRY poses{}{}", truth.size(), odom.size(),
                 undecodable ? fmt::format(", {} undecodable messages skipped", undecodable) : "",
                 reader.truncated() ? fmt::format(", log truncated at byte {}", reader.truncated_at()) : "");
    return 0;
  });
}
