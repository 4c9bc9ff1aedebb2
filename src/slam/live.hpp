#pragma once
// mbot_slam's live loop: a SlamNode wired to LCM (LIDAR, MBOT_ODOMETRY, the mapping pose channel
// and MBOT_SYSTEM_RESET in; SLAM_POSE, SLAM_PARTICLES, SLAM_STATUS and SLAM_MAP out), with the
// checkpoint of --state-dir (resumed after a restart), the relocalized pose file and the map saved
// on exit. The node decides; this module only moves messages and files.
#include <atomic>
#include <optional>
#include <string>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"
#include "slam/slam_params.hpp"
#include "slam/slam_system.hpp"

namespace botlab::slam {

struct LiveOptions {
  std::string lcm_url;
  Mode mode = Mode::kFullSlam;
  bool listen_for_mode = false;      // idle until MBOT_SYSTEM_RESET sets a mode
  std::string map_file;              // the map given (also what a reset without a file reloads)
  std::string pose_channel = "auto";  // mapping-only: SLAM_POSE, TRUE_POSE or auto
  std::optional<Pose2D> initial_pose;
  bool random_initial_pos = false;   // relocalize on the map given
  bool relocalize_on_reset = false;
  bool continue_in_slam = false;
  std::string relocalization_file;   // default relocalized_pose.txt
  std::string state_dir;             // checkpoints (none when empty)
  double checkpoint_period_s = 2.0;
  std::string save_map;              // saved on exit (cropped) when set
};

/// Runs until `stop` is set; returns the exit status.
int run_live(const LiveOptions& options, const SlamParams& params, std::optional<OccupancyGrid> map,
             const std::atomic<bool>& stop);

/// "x,y,theta" (commas or spaces) to a pose; throws std::invalid_argument naming `flag`.
Pose2D parse_pose(const std::string& text, const std::string& flag = "--initial-pose");

}  // namespace botlab::slam
