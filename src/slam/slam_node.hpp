#pragma once
// The live mbot_slam process without its I/O (like motion::MotionNode): the SlamRunner, the
// MBOT_SYSTEM_RESET protocol (docs/protocol.md §2), and what the process publishes when:
// SLAM_POSE and SLAM_PARTICLES after each update (not in mapping-only mode, whose poses come from
// SLAM_POSE), SLAM_STATUS every second and at once after a reset, SLAM_MAP every
// map_publish_period, a report line every 5 s, the relocalized pose once, and when a checkpoint
// is due. The process (src/slam/apps/mbot_slam_main.cpp) feeds it decoded messages and the time,
// publishes what it returns, and does the file work (maps named by a reset, checkpoints).
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/mbot_slam_reset_t.hpp>
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/particles_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/slam_status_t.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "slam/slam_runner.hpp"

namespace botlab::slam {

/// MBOT_SYSTEM_RESET's slam_mode code (docs/protocol.md §2), kInvalid for an unknown code.
Mode mode_from_code(int code);
/// SLAM_PARTICLES of the system's current particles.
mbot_lcm_msgs::particles_t particles_message(const SlamSystem& slam);

struct SlamNodeOptions {
  bool relocalize_on_reset = false;  // mbot_slam --relocalize-on-reset
  bool continue_in_slam = false;     // after relocalization switch to full SLAM
  bool checkpoints = false;          // --state-dir given: say when a checkpoint is due
  double checkpoint_period_s = 2.0;
  double report_period_s = 5.0;
  double status_period_s = 1.0;
  std::string map_path;              // SLAM_STATUS.map_path (the map file given, if any)
};

/// What to publish and do after an input or a tick; cleared by SlamNode::take_output().
struct SlamNodeOutput {
  std::vector<mbot_lcm_msgs::pose2D_t> poses;         // SLAM_POSE
  std::vector<mbot_lcm_msgs::particles_t> particles;  // SLAM_PARTICLES
  std::optional<mbot_lcm_msgs::slam_status_t> status;  // SLAM_STATUS
  std::optional<mbot_lcm_msgs::occupancy_grid_t> map;  // SLAM_MAP
  std::optional<RelocalizationResult> relocalized;     // the relocalized pose, once per relocalization
  bool checkpoint_due = false;                         // save SlamSystem's pose and map now
  std::vector<std::string> log;                        // lines for the user
};

class SlamNode {
 public:
  /// `map`: the map the process was given (--map), used to localize on when SLAM has none.
  SlamNode(const SlamParams& params, Mode mode, SlamNodeOptions options, std::optional<OccupancyGrid> map);

  SlamRunner& runner() { return runner_; }
  const SlamSystem& slam() const { return runner_.slam(); }

  void on_odometry(const mbot_lcm_msgs::pose2D_t& msg, int64_t now);
  void on_lidar(const mbot_lcm_msgs::lidar_t& msg, int64_t now);
  /// The mapping-only pose source (SLAM_POSE or TRUE_POSE); ignored in the other modes.
  void on_mapping_pose(const mbot_lcm_msgs::pose2D_t& msg, int64_t now);
  /// An MBOT_SYSTEM_RESET. `new_map`: the map of msg.slam_map_location, loaded by the caller
  /// (nullptr if none was named); `map_error`: why it could not be loaded (the reset is refused).
  void on_reset(const mbot_lcm_msgs::mbot_slam_reset_t& msg, const OccupancyGrid* new_map, const std::string& map_error);
  /// Periodic work at time `now`: status, report line, map, checkpoint.
  void tick(int64_t now);
  /// The output gathered since the last call.
  SlamNodeOutput take_output();

  int64_t resets_rejected() const { return resets_rejected_; }

 private:
  SlamRunner runner_;
  SlamNodeOptions options_;
  std::optional<OccupancyGrid> map_;
  int64_t map_period_us_;
  SlamNodeOutput out_;
  bool recorded_ = false;  // the relocalization was reported
  int64_t resets_rejected_ = 0;
  int64_t last_status_ = 0, last_map_ = 0, last_checkpoint_ = 0;
  int64_t last_report_ = -1, updates_at_report_ = 0, scans_at_report_ = 0;
};

}  // namespace botlab::slam
