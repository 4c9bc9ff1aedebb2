#pragma once
// The recorded logs' scenarios, each fully determined by its name and fixed seeds:
//   center_maze           the robot standing still in the convex course arena (30 s)
//   drive_square          4 loops of the 1 m square in the drive-square course arena
//   drive_maze            a circuit through a generated maze with free-standing posts
//   drive_maze_full_rays  the start of the same circuit with every lidar sample kept (short)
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

const std::vector<std::string>& scenario_names();
/// Throws std::invalid_argument for an unknown name. `data_dir` holds botlab_maps/ (the repository's data/).
Scenario make_scenario(const std::string& name, const std::string& data_dir);

/// Runs a scenario with the firmware robot; messages go to `sink`.
OfflineResult run_scenario(const Scenario& scenario, const MessageSink& sink);

/// Runs a scenario into an LCM log at `log_path`; writes `<stem>.map` and `<stem>.png` of the
/// ground truth beside it when `ground_truth_stem` is not empty.
OfflineResult write_scenario_log(const Scenario& scenario, const std::string& log_path,
                                 const std::string& ground_truth_stem = "");

}  // namespace botlab::sim
