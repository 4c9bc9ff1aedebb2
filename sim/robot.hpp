#pragma once
// The robot side of the simulator as the engine sees it: commands in (what the host sends the
// Pico), one fixed step, the Pico's telemetry of that step and the exact ground-truth pose out.
// FirmwareRobot (sim/firmware_robot.hpp) runs the real firmware library on the motor/encoder/IMU
// plant; IdealRobot is a kinematic stand-in for tests of the engine itself.
#include <mbot_lcm_msgs/mbot_encoders_t.hpp>
#include <mbot_lcm_msgs/mbot_imu_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/timestamp_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include <cstdint>

#include "common/pose2d.hpp"

namespace botlab::sim {

/// What the Pico sends per control tick (the channels the logs carry).
struct RobotTelemetry {
  bool valid = false;  // false before the first timesync: nothing is sent
  mbot_lcm_msgs::mbot_encoders_t encoders;
  mbot_lcm_msgs::pose2D_t odometry;
  mbot_lcm_msgs::mbot_imu_t imu;
  mbot_lcm_msgs::twist2D_t vel;
};

class SimulatedRobot {
 public:
  virtual ~SimulatedRobot() = default;
  virtual void on_timesync(const mbot_lcm_msgs::timestamp_t& msg) = 0;
  virtual void on_velocity_command(const mbot_lcm_msgs::twist2D_t& msg) = 0;
  /// Advances the robot by dt seconds (one control tick).
  virtual void step(double dt) = 0;
  /// The telemetry of the last step.
  virtual const RobotTelemetry& telemetry() const = 0;
  /// Exact pose in the world frame.
  virtual Pose2D true_pose() const = 0;
  /// Moves the robot (ground truth only), e.g. to resolve a collision.
  virtual void set_true_pose(const Pose2D& pose) = 0;
};

/// A perfect unicycle that follows commands after a first-order lag, with exact odometry.
class IdealRobot : public SimulatedRobot {
 public:
  explicit IdealRobot(const Pose2D& start, double time_constant_s = 0.05);
  void on_timesync(const mbot_lcm_msgs::timestamp_t& msg) override;
  void on_velocity_command(const mbot_lcm_msgs::twist2D_t& msg) override;
  void step(double dt) override;
  const RobotTelemetry& telemetry() const override { return telemetry_; }
  Pose2D true_pose() const override { return pose_; }
  void set_true_pose(const Pose2D& pose) override { pose_ = pose; }

 private:
  Pose2D pose_, start_, odom_;
  double tau_;
  double v_ = 0.0, w_ = 0.0, v_cmd_ = 0.0, w_cmd_ = 0.0;
  bool synced_ = false;
  int64_t offset_us_ = 0;
  int64_t clock_us_ = 0;
  RobotTelemetry telemetry_;
};

}  // namespace botlab::sim
