#pragma once
// The simulator's parameters (config section "sim"): which world, where the robot starts, the
// fixed-step clock, the message rates and the seed. The lidar has its own section ("lidar").
#include <cstdint>
#include <string>

#include "firmware/plant/plant.hpp"
#include "sim/maze.hpp"
#include "sim/world.hpp"

namespace botlab::sim {

struct SimParams {
  std::string world = "maze";  // "maze" = generated from sim.maze, else a .map or .world file
  MazeParams maze;
  plant::PlantParams plant;    // motors, wheels, encoders, IMU (firmware/plant)
  double start_x = 0.0;        // m, world frame (odometry starts at 0 here)
  double start_y = 0.0;
  double start_theta = 0.0;    // rad
  int step_hz = 220;           // fixed simulation step = firmware control tick
  double true_pose_hz = 100.0; // TRUE_POSE rate
  double timesync_hz = 1.0;    // MBOT_TIMESYNC rate (the bridge's)
  int64_t start_utime = 1700000000000000;  // offline clock origin (µs since the epoch)
  int64_t seed = 1;            // robot noise seed (the lidar has its own)

  template <class V>
  void visit(V& v) {
    v("world", world, "'maze' (generated from sim.maze) or a .map / .world file");
    v.section("maze", maze);
    v.section("plant", plant);
    v("start_x", start_x, "robot start x (m)");
    v("start_y", start_y, "robot start y (m)");
    v("start_theta", start_theta, "robot start heading (rad)");
    v("step_hz", step_hz, "fixed simulation step rate (Hz), the firmware control tick");
    v("true_pose_hz", true_pose_hz, "TRUE_POSE publishing rate (Hz)");
    v("timesync_hz", timesync_hz, "MBOT_TIMESYNC rate (Hz)");
    v("start_utime", start_utime, "offline clock start (us since the Unix epoch)");
    v("seed", seed, "robot noise seed");
  }
};

/// The world sim.world names: the maze generated from sim.maze, or a .map / .world file.
/// Throws WorldError.
World world_from_params(const SimParams& params);

}  // namespace botlab::sim
