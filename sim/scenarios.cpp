#include "sim/scenarios.hpp"

#include <stdexcept>

#include "common/lcm_log.hpp"
#include "firmware/control/calibration.hpp"
#include "motion/paths.hpp"
#include "sim/firmware_robot.hpp"
#include "sim/maze.hpp"

namespace botlab::sim {

const std::vector<std::string>& scenario_names() {
  static const std::vector<std::string> names = {"center_maze", "drive_square", "drive_maze", "drive_maze_full_rays"};
  return names;
}

Scenario make_scenario(const std::string& name, const std::string& data_dir) {
  Scenario s;
  s.name = name;
  s.run.channels = log_channels();
  const std::string maps = data_dir + "/botlab_maps/";
  if (name == "center_maze") {
    s.world = load_world(maps + "convex_10mx10m_5cm.map");
    s.sim.seed = 11;
    s.lidar.seed = 12;
    s.run.duration_s = 30.0;
  } else if (name == "drive_square") {
    s.world = load_world(maps + "drive_square_10mx10m_5cm.map");
    s.sim.seed = 21;
    s.lidar.seed = 22;
    s.run.duration_s = 90.0;
    s.run.make_path = [](const Pose2D& odom) { return motion::square_path(odom, 1.0, 4); };
  } else if (name == "drive_maze" || name == "drive_maze_full_rays") {
    s.sim.maze.seed = 5;
    const Maze maze = Maze::generate(s.sim.maze);
    s.world = maze.world();
    s.sim.world = "maze";
    s.sim.seed = 31;
    s.lidar.seed = 32;
    const std::vector<Point2> full = maze.circuit();
    const std::vector<Point2> circuit(full.begin() + 1, full.end());
    s.run.make_path = [circuit](const Pose2D& odom) { return motion::waypoint_path(odom, circuit); };
    s.run.duration_s = 120.0;
    if (name == "drive_maze_full_rays") {
      s.lidar.full_rays = true;
      s.run.duration_s = 25.0;  // keeps the log under 10 MB
    }
  } else if (name == "drive_building") {
    return building_scenario(1);
  } else {
    throw std::invalid_argument("unknown scenario '" + name + "'");
  }
  return s;
}

Scenario building_scenario(int64_t seed) {
  Scenario s;
  s.name = "drive_building";
  s.run.channels = log_channels();
  s.sim.maze.columns = 9;
  s.sim.maze.rows = 9;
  s.sim.maze.tile_size = 4.6;
  s.sim.maze.extra_openings = 24;
  s.sim.maze.obstacles = 12;
  s.sim.maze.obstacle_size = 0.3;
  s.sim.maze.seed = 100 + seed;
  const Maze maze = Maze::generate(s.sim.maze);
  s.world = maze.world();
  s.sim.world = "maze";
  s.sim.seed = 200 + seed;
  s.lidar.seed = 300 + seed;
  s.motion.carrot.max_speed = 0.5;
  const std::vector<Point2> full = maze.circuit();
  const std::vector<Point2> circuit(full.begin() + 1, full.end());
  s.run.make_path = [circuit](const Pose2D& odom) { return motion::waypoint_path(odom, circuit); };
  s.run.duration_s = 1500.0;
  s.run.steer_on_truth = true;  // odometry alone would not keep a 200 m route off the walls
  return s;
}

OfflineResult run_scenario(const Scenario& s, const MessageSink& sink) {
  const Pose2D start{s.sim.start_x, s.sim.start_y, s.sim.start_theta};
  auto robot = std::make_unique<FirmwareRobot>(s.sim.plant, firmware::FirmwareParams{}, firmware::table2_calibration(),
                                               start, static_cast<uint64_t>(s.sim.seed));
  return run_offline(s.run, s.sim, s.lidar, s.motion, s.world, std::move(robot), sink);
}

OfflineResult write_scenario_log(const Scenario& s, const std::string& log_path, const std::string& ground_truth_stem) {
  LogWriter writer(log_path);
  const OfflineResult r = run_scenario(s, [&writer](int64_t t, const std::string& channel, const std::vector<uint8_t>& b) {
    writer.write(t, channel, b.data(), static_cast<int64_t>(b.size()));
  });
  if (!ground_truth_stem.empty()) save_ground_truth(s.world, ground_truth_stem);
  return r;
}

}  // namespace botlab::sim
