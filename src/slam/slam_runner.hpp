#pragma once
// Wires decoded LCM messages to a SlamSystem: buffers scans until the odometry (or external pose)
// reaches their end time, processes them in order, times each update and records what a replay
// writes out. Shared by the live process and --replay, so both behave the same.
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "slam/slam_system.hpp"

namespace botlab::slam {

struct ParticleSnapshot {
  int64_t utime = 0;
  std::vector<Particle> particles;
};

class SlamRunner {
 public:
  SlamRunner(const SlamParams& params, Mode mode);

  SlamSystem& slam() { return *slam_; }
  const SlamSystem& slam() const { return *slam_; }
  /// Replaces the system (mode switch without retaining anything, e.g. a new map).
  void rebuild(Mode mode);

  /// An MBOT_SYSTEM_RESET as docs/protocol.md §2 describes it. `new_map`: the map of the
  /// message's slam_map_location, loaded by the caller (nullptr for none); `fallback_map`: a map
  /// the process was given (--map), used for localization when SLAM has none; `relocalize`: a
  /// reset to localization without retain_pose relocalizes globally instead of starting at the
  /// origin (mbot_slam --relocalize-on-reset).
  struct ResetResult {
    bool accepted = false;
    bool relocalizing = false;
    std::string refusal;  // why not accepted
  };
  ResetResult reset(Mode next, bool retain_pose, const OccupancyGrid* new_map, const OccupancyGrid* fallback_map,
                    bool relocalize);

  /// arrival_utime: when the message arrived (now_utime() live, the event's time in a replay);
  /// stamps are judged against it (SlamSystem::add_odometry, common/stamp_gate.hpp).
  void on_odometry(const mbot_lcm_msgs::pose2D_t& msg, int64_t arrival_utime);
  void on_external_pose(const mbot_lcm_msgs::pose2D_t& msg, int64_t arrival_utime);
  void on_lidar(const mbot_lcm_msgs::lidar_t& msg, int64_t arrival_utime);
  /// Processes every pending scan regardless of readiness (end of a log).
  void flush();

  /// Called after each update that produced a pose.
  std::function<void(const SlamSystem&)> on_update;

  const std::vector<StampedPose>& trajectory() const { return trajectory_; }
  const std::vector<double>& update_seconds() const { return update_seconds_; }
  const std::vector<ParticleSnapshot>& snapshots() const { return snapshots_; }
  int snapshot_every = 0;  // keep the particles every n-th update (0 = never)
  int64_t scans_forced = 0;  // processed before their odometry arrived (queue full or flush)
  /// Scans whose per-ray times were unusable (no motion correction for them).
  int64_t bad_ray_times() const { return bad_times_; }

 private:
  void drain(size_t keep);
  SlamParams params_;
  std::unique_ptr<SlamSystem> slam_;
  std::deque<LaserScan> pending_;
  std::vector<StampedPose> trajectory_;
  std::vector<double> update_seconds_;
  std::vector<ParticleSnapshot> snapshots_;
  int64_t bad_times_ = 0;
};

}  // namespace botlab::slam
