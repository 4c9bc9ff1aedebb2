#pragma once
// Offline replay of an LCM log through SLAM (mbot_slam --replay): deterministic, as fast as the
// machine allows. Two passes: a survey (channels, ground truth, the first scan) and the replay
// through a SlamRunner; then the outputs in a directory: map.map (cropped to known space),
// map.png, trajectory.tum, graph_trajectory.tum (pose graph on), particles.txt (when kept),
// relocalized_pose.txt and report.json (counters, drops, timings, map, relocalization against the
// truth when the log has it).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"
#include "slam/slam_params.hpp"
#include "slam/slam_system.hpp"

namespace botlab::slam {

struct ReplayOptions {
  std::string log;
  std::string output_dir = "out/slam";
  Mode mode = Mode::kFullSlam;
  std::string pose_channel = "auto";  // mapping-only: SLAM_POSE, TRUE_POSE or auto
  std::optional<Pose2D> initial_pose;
  bool initial_pose_from_truth = false;
  bool random_initial_pos = false;      // relocalize on the map given
  bool continue_in_slam = false;        // after relocalization: full SLAM (default: localization)
  std::string relocalization_file;      // also written to output_dir/relocalized_pose.txt
  int particles_every = 0;              // keep the particles every n-th update
  double skip_seconds = 0.0;
  bool quiet = false;                   // no progress bar, no summary
};

/// What the first pass finds in a log.
struct LogSurvey {
  std::map<std::string, int64_t> channel_counts;
  std::vector<StampedPose> truth;  // TRUE_POSE, in order
  int64_t first_time = -1, last_time = 0;
  int64_t first_lidar = -1;        // end time of the first scan after skip_seconds
};
LogSurvey survey_log(const std::string& path, double skip_seconds);

/// "t x y theta" of a converged relocalization (nothing when not converged or path is empty).
void write_relocalized_pose(const std::string& path, const RelocalizationResult& r);

/// Replays and writes the outputs. Returns the process exit status: 0, or 2 with the reason
/// logged (a log without LIDAR, without the poses or odometry the mode needs, or without
/// TRUE_POSE for initial_pose_from_truth). Throws on files that cannot be read or written.
int replay_log(const ReplayOptions& options, const SlamParams& params, const std::optional<OccupancyGrid>& map);

}  // namespace botlab::slam
