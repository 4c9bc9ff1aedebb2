#pragma once
// The deterministic heart of the simulator: a fixed-step clock (step_hz, integer microsecond
// times, no wall clock), the robot side (SimulatedRobot), the lidar casting every sample from
// the pose at its own time, and the TRUE_POSE timer. The same core runs offline (as fast as
// the CPU allows, sim/offline.hpp) and in real time (sim/apps/sim_main.cpp paces it and puts
// the robot behind a pseudo-terminal).
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <memory>
#include <optional>
#include <vector>

#include "sim/lidar.hpp"
#include "sim/robot.hpp"
#include "sim/sim_params.hpp"
#include "sim/world.hpp"

namespace botlab::sim {

struct StepOutput {
  std::vector<mbot_lcm_msgs::lidar_t> scans;     // completed this step
  std::optional<mbot_lcm_msgs::pose2D_t> true_pose;  // when a TRUE_POSE is due
  StampedPose from, to;  // the true pose at the step's start and end (for sensors outside the core)
};

class SimCore {
 public:
  /// Throws std::invalid_argument on a step rate outside [10, 10000] Hz.
  SimCore(const SimParams& params, const LidarParams& lidar, World world, std::unique_ptr<SimulatedRobot> robot,
          const Pose2D& lidar_mount, double footprint_radius);

  /// Time of the current step's start (µs, the offline clock or the paced real clock).
  int64_t now() const { return time_of(step_); }
  int64_t next_time() const { return time_of(step_ + 1); }
  double step_seconds() const { return static_cast<double>(next_time() - now()) * 1e-6; }
  /// Advances one fixed step.
  StepOutput step();

  SimulatedRobot& robot() { return *robot_; }
  const World& world() const { return world_; }
  int64_t steps() const { return step_; }
  /// Steps in which the robot's footprint would have entered a wall (the robot is held back).
  int64_t collisions() const { return collisions_; }
  const LidarSim& lidar() const { return lidar_; }
  /// Puts the robot at `pose` (the true pose only: the Pico, its odometry and the lidar are not
  /// told, as when the robot is picked up). False, and nothing changes, for a non-finite pose or
  /// one where the footprint would overlap a wall.
  bool teleport(const Pose2D& pose);
  /// Off: no scans (another lidar model, such as the emulated RPLidar on a pty, takes over).
  void set_lidar_enabled(bool enabled) { lidar_enabled_ = enabled; }

 private:
  int64_t time_of(int64_t k) const;
  SimParams params_;
  World world_;
  std::unique_ptr<SimulatedRobot> robot_;
  LidarSim lidar_;
  double footprint_radius_;
  int64_t step_ = 0;
  int64_t collisions_ = 0;
  int64_t next_true_pose_ = 0;
  bool lidar_enabled_ = true;
};

}  // namespace botlab::sim
