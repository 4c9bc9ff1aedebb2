#pragma once
// The logic of mbot_motion_controller without I/O: it takes the messages the process receives
// and the current time, and says what to publish. Follows CONTROLLER_PATH with the carrot
// controller using SLAM_POSE while SLAM publishes it (fresher than slam_pose_timeout), else
// MBOT_ODOMETRY; a SLAM pose is brought up to date with the odometry since its stamp (SLAM
// publishes once per scan, ~7 Hz: at 0.4 m/s the raw pose is up to 6 cm old); publishes nothing before the first MBOT_TIMESYNC; acknowledges every accepted
// path (mbot_message_received_t with creation_time = path.utime); an empty path stops the robot.
#include <mbot_lcm_msgs/mbot_message_received_t.hpp>
#include <mbot_lcm_msgs/path2D_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/timestamp_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include <cstdint>
#include <optional>

#include "common/plausibility.hpp"
#include "common/pose2d.hpp"
#include "common/pose_buffer.hpp"
#include "motion/carrot_controller.hpp"
#include "motion/safety_layer.hpp"
#include "motion/stuck_detector.hpp"

namespace botlab::motion {

struct MotionNodeParams {
  CarrotParams carrot;
  double command_rate_hz = 25.0;
  double slam_pose_timeout_s = 0.5;  // older SLAM poses fall back to odometry
  PlausibleLimits plausible;          // poses and waypoints outside are rejected
  SafetyParams safety;  // applied by mbot_motion_controller to every command (motion/safety_layer.hpp)
  StuckParams stuck;    // motion/stuck_detector.hpp

  template <class V>
  void visit(V& v) {
    v.section("carrot", carrot);
    v.section("plausible", plausible);
    v("command_rate_hz", command_rate_hz, "MBOT_VEL_CMD publishing rate (Hz)");
    v("slam_pose_timeout_s", slam_pose_timeout_s, "use odometry when SLAM_POSE is older than this (s)");
    v.section("safety", safety);
    v.section("stuck", stuck);
  }
};

class MotionNode {
 public:
  explicit MotionNode(const MotionNodeParams& params = {});

  /// A new path. Returns the acknowledgement to publish on MSG_CONFIRM, or nullopt if the path
  /// was refused (non-finite or implausible poses: counted in rejected_paths()) or no timesync has arrived yet
  /// (the path is kept and acknowledged when it is sent again after the timesync).
  std::optional<mbot_lcm_msgs::mbot_message_received_t> on_path(const mbot_lcm_msgs::path2D_t& path, int64_t now);
  /// Poses outside params().plausible are dropped (counted in rejected_poses()).
  void on_slam_pose(const mbot_lcm_msgs::pose2D_t& pose, int64_t now);
  void on_odometry(const mbot_lcm_msgs::pose2D_t& pose, int64_t now);
  void on_timesync(const mbot_lcm_msgs::timestamp_t& msg, int64_t now);

  /// The command to publish now (call at command_rate_hz): nullopt before the first timesync,
  /// zero without a path, a pose, or once the path is done.
  std::optional<mbot_lcm_msgs::twist2D_t> tick(int64_t now);

  const CarrotController& controller() const { return controller_; }
  bool synced() const { return synced_; }
  bool using_slam(int64_t now) const;
  /// The pose the controller uses now: the SLAM pose moved on by the odometry since its stamp
  /// (when odometry covers that stamp), else the raw SLAM pose; odometry when SLAM is stale.
  std::optional<Pose2D> current_pose(int64_t now) const;
  int64_t rejected_paths() const { return rejected_paths_; }
  int64_t paths_accepted() const { return paths_accepted_; }
  int64_t rejected_poses() const { return rejected_poses_; }
  /// Times the odometry clock went back (or a far-future stamp was followed by normal ones) and
  /// the odometry history started over.
  int64_t odometry_clock_resets() const { return odometry_clock_resets_; }
  const MotionNodeParams& params() const { return params_; }

 private:
  MotionNodeParams params_;
  CarrotController controller_;
  bool synced_ = false;
  std::optional<mbot_lcm_msgs::pose2D_t> slam_pose_, odometry_;
  PoseBuffer odometry_history_{100000, 1'000'000};  // the last second of odometry, by utime
  int64_t slam_received_ = 0;
  int64_t current_path_utime_ = -1;
  int32_t current_path_length_ = -1;
  int64_t rejected_paths_ = 0;
  int64_t paths_accepted_ = 0;
  int64_t rejected_poses_ = 0;
  int64_t odometry_clock_resets_ = 0;
};

}  // namespace botlab::motion
