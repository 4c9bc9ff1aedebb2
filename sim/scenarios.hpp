#pragma once
// The recorded logs' scenarios, each fully determined by its name and fixed seeds:
//   center_maze           the robot standing still in the convex course arena (30 s)
//   drive_square          4 loops of the 1 m square in the drive-square course arena
//   drive_maze            a circuit through a generated maze with free-standing posts
//   drive_maze_full_rays  the start of the same circuit with every lidar sample kept (short)
// and one generated on demand, not recorded in logs/ (its log is ~20 MB):
//   drive_building        a circuit through a building of 9 x 9 rooms, 41.4 m square (building_scenario(1))
#include <string>
#include <vector>

#include "motion/motion_node.hpp"
#include "sim/lidar.hpp"
#include "sim/offline.hpp"
#include "sim/sim_params.hpp"
#include "sim/world.hpp"

namespace botlab::sim {

struct Scenario {
  std::string name;
  World world;
  SimParams sim;
  LidarParams lidar;
  motion::MotionNodeParams motion;
  OfflineScenario run;
};

/// The recorded scenarios (logs/); make_scenario also knows "drive_building".
const std::vector<std::string>& scenario_names();
/// A building larger than the SLAM map's starting grid: 9 x 9 rooms of 4.6 m (a generated maze
/// with wide doors between rooms, loops and pillars), the robot driving from the corner room at
/// the origin through the far corners and back at 0.5 m/s, steering on the true pose (odometry
/// drifts as usual and is what the log has). `seed` sets the building, the robot's
/// and the lidar's noise.
Scenario building_scenario(int64_t seed);
/// Throws std::invalid_argument for an unknown name. `data_dir` holds botlab_maps/ (the repository's data/).
Scenario make_scenario(const std::string& name, const std::string& data_dir);

/// Runs a scenario with the firmware robot; messages go to `sink`.
OfflineResult run_scenario(const Scenario& scenario, const MessageSink& sink);

/// Runs a scenario into an LCM log at `log_path`; writes `<stem>.map` and `<stem>.png` of the
/// ground truth beside it when `ground_truth_stem` is not empty.
OfflineResult write_scenario_log(const Scenario& scenario, const std::string& log_path,
                                 const std::string& ground_truth_stem = "");

}  // namespace botlab::sim
