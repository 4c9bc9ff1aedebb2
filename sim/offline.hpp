#pragma once
// Offline mode: the whole robot side (robot, lidar, ground truth) plus the host side the logs
// need (MBOT_TIMESYNC at timesync_hz as the serial bridge sends it, the carrot controller of
// mbot_motion_controller following one path on odometry, or on the true pose) on the SimCore's fixed-step clock.
// Runs as fast as the CPU allows; the same inputs and seeds give the same messages, byte for
// byte. Every message goes to a sink (e.g. an LCM log writer) with its publication time.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "motion/motion_node.hpp"
#include "sim/sim_core.hpp"

namespace botlab::sim {

/// (publication time µs, channel, LCM-encoded message)
using MessageSink = std::function<void(int64_t, const std::string&, const std::vector<uint8_t>&)>;

struct OfflineScenario {
  /// Builds the path from the robot's odometry pose when it is sent; empty function: no path
  /// (the robot stands still).
  std::function<std::vector<Pose2D>(const Pose2D& odometry)> make_path;
  double path_at_s = 1.5;    // when the path is sent (after the first timesync)
  double duration_s = 60.0;  // hard limit
  double linger_s = 1.0;     // keep running this long after the path is done
  /// The controller steers on TRUE_POSE (given to it as SLAM_POSE: an ideal localization) instead
  /// of odometry, so that a long route stays on its path while odometry drifts as it does.
  bool steer_on_truth = false;
  /// Channels passed to the sink (empty: all of them).
  std::set<std::string> channels;
};

struct OfflineResult {
  double sim_seconds = 0.0;
  bool path_done = false;
  double path_done_at_s = -1.0;
  int64_t collisions = 0;
  std::map<std::string, int64_t> messages;  // per channel, as passed to the sink
  Pose2D final_true_pose;
  Pose2D final_odometry;
};

/// Runs a scenario. `robot` must start at (params.start_x, start_y, start_theta).
OfflineResult run_offline(const OfflineScenario& scenario, const SimParams& params, const LidarParams& lidar,
                          const motion::MotionNodeParams& motion, World world, std::unique_ptr<SimulatedRobot> robot,
                          const MessageSink& sink);

/// The channels of the course-style logs: LIDAR, MBOT_ODOMETRY, MBOT_IMU, MBOT_ENCODERS,
/// MBOT_VEL, MBOT_VEL_CMD, MBOT_TIMESYNC, TRUE_POSE.
std::set<std::string> log_channels();

}  // namespace botlab::sim
