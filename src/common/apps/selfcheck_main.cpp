// botlab_selfcheck: exercises the foundation end to end and says what it did: loads the robot
// model, renders each course map to PNG with its cell statistics, and round-trips a message over
// an in-process LCM bus.
#include <mbot_lcm_msgs/timestamp_t.hpp>

#include "common/cli.hpp"
#include <filesystem>
#include <iostream>

#include "common/channels.hpp"
#include "common/grid_image.hpp"
#include "common/lcm_bus.hpp"
#include "common/map_file.hpp"
#include "common/robot_model.hpp"
#include "common/time.hpp"

namespace fs = std::filesystem;
using namespace botlab;

int main(int argc, char** argv) {
  botlab::cli::App app("botlab foundation self-check");
  std::string maps_dir, out_dir = "out/run", urdf = default_urdf_path();
  app.add_option("--maps", maps_dir, "Directory of .map files to render")->required();
  app.add_option("--output-dir", out_dir, "Where to write the pictures");
  app.add_option("--urdf", urdf, "Robot description");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;

  try {
    const RobotModel robot = load_robot_model(urdf);
    std::cout << "robot model " << robot.name << " from " << urdf << ":\n"
              << "  wheel radius " << robot.wheel_radius << " m, track " << robot.track_width
              << " m, footprint diameter " << 2 * robot.footprint_radius << " m, lidar at ("
              << robot.lidar_mount.x << ", " << robot.lidar_mount.y << ") yaw " << robot.lidar_mount.theta
              << " rad, height " << robot.lidar_height << " m\n";

    fs::create_directories(out_dir);
    std::vector<fs::path> maps;
    for (const auto& entry : fs::directory_iterator(maps_dir)) {
      if (entry.path().extension() == ".map") maps.push_back(entry.path());
    }
    std::sort(maps.begin(), maps.end());
    for (const auto& path : maps) {
      const OccupancyGrid grid = load_map_file(path.string());
      int64_t occupied = 0, free_cells = 0;
      for (int8_t v : grid.cells()) {
        occupied += v > 0;
        free_cells += v < 0;
      }
      const fs::path png = fs::path(out_dir) / (path.stem().string() + ".png");
      viz::GridImage(grid, 2).save(png.string());
      std::cout << "map " << path.filename().string() << ": " << grid.width() << " x " << grid.height() << " at "
                << grid.meters_per_cell() << " m, " << occupied << " occupied, " << free_cells << " free, "
                << grid.num_cells() - occupied - free_cells << " unknown cells -> " << png.string() << "\n";
    }

    LcmBus bus("memq://");
    int64_t echoed = -1;
    bus.subscribe<mbot_lcm_msgs::timestamp_t>(channels::kTimesync,
                                              [&](const mbot_lcm_msgs::timestamp_t& t) { echoed = t.utime; });
    mbot_lcm_msgs::timestamp_t ts;
    ts.utime = now_utime();
    bus.publish(channels::kTimesync, ts);
    bus.handle_timeout(100);
    std::cout << "LCM bus (memq://): published " << channels::kTimesync << " utime " << ts.utime << ", received "
              << (echoed == ts.utime ? "the same message" : "nothing") << "\n";
    return echoed == ts.utime ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "botlab_selfcheck: " << e.what() << "\n";
    return 1;
  }
}
