#pragma once
// SLAM state that survives kill -9: the map, the pose and the odometry the pose was estimated at,
// written together to one file in a state directory, atomically (a temporary file, fsync, then
// rename: a reader sees the previous checkpoint or the new one, never half of one). On restart
// mbot_slam continues full SLAM on the checkpoint's map, and places itself in the old frame by
// moving the checkpoint pose by the odometry since (the Pico's odometry runs on while SLAM is
// down), so SLAM_POSE resumes in the same frame.
#include <optional>
#include <stdexcept>
#include <string>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"

namespace botlab::slam {

struct Checkpoint {
  StampedPose pose;    // the SLAM pose
  Pose2D odometry;     // the odometry at pose.utime
  OccupancyGrid map;
};

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// dir/slam_checkpoint.txt. Throws CheckpointError if it cannot be written.
std::string checkpoint_path(const std::string& dir);
void save_checkpoint(const std::string& dir, const Checkpoint& checkpoint);
/// nullopt if there is none; throws CheckpointError if there is one and it is malformed.
std::optional<Checkpoint> load_checkpoint(const std::string& dir);

}  // namespace botlab::slam
