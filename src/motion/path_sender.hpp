#pragma once
// What drive_square and drive_maze do, without I/O: send a path on CONTROLLER_PATH, re-send it
// every resend_period_s until mbot_motion_controller acknowledges it, follow the robot's pose
// along the path's waypoints (in order, each within visit_radius, the last within
// final_tolerance) until it is done, and notice a controller restart: when MBOT_VEL_CMD stops for
// controller_lost_s and then comes back, the new controller has no path, so what remains of the
// path (from the robot's pose on) is sent again, with a new stamp, until acknowledged.
#include <mbot_lcm_msgs/path2D_t.hpp>

#include <cstdint>
#include <optional>
#include <vector>

#include "common/pose2d.hpp"

namespace botlab::motion {

struct PathSenderParams {
  double resend_period_s = 1.0;
  double controller_lost_s = 0.5;  // 12 periods of the controller's 25 Hz commands
  double visit_radius = 0.3;      // m, an intermediate waypoint counts as passed this close
  double final_tolerance = 0.1;   // m, the path is done this close to its last pose
};

class PathSender {
 public:
  PathSender(std::vector<Pose2D> path, const PathSenderParams& params = {});

  /// The message to publish now, if any. now_us: a monotonic clock; utime: the stamp for a new
  /// message (wall clock).
  std::optional<mbot_lcm_msgs::path2D_t> tick(int64_t now_us, int64_t utime);
  void on_pose(const Pose2D& pose);
  /// An MSG_CONFIRM for CONTROLLER_PATH with this creation_time.
  void on_ack(int64_t creation_time);
  /// An MBOT_VEL_CMD arrived (the controller is alive).
  void on_command(int64_t now_us);

  bool done() const { return next_ >= path_.size(); }
  bool acknowledged() const { return acked_; }
  /// Waypoints passed so far (path[0] is the start).
  size_t progress() const { return next_; }
  int controller_restarts() const { return restarts_; }
  const std::vector<Pose2D>& path() const { return path_; }

 private:
  std::vector<Pose2D> path_;
  PathSenderParams params_;
  size_t next_ = 0;
  std::optional<Pose2D> pose_;
  std::optional<mbot_lcm_msgs::path2D_t> msg_;  // the message being sent until acknowledged
  bool acked_ = false;
  bool resend_remaining_ = false;  // a restarted controller needs what remains of the path
  int64_t last_send_us_ = 0;
  bool sent_ = false;
  int64_t last_command_us_ = 0;
  bool commands_seen_ = false;
  bool lost_ = false;
  int restarts_ = 0;
};

}  // namespace botlab::motion
