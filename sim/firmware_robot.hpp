#pragma once
// The simulated MBot: the real firmware library (firmware/control) stepped once per simulation
// step, driving the motor/encoder/IMU plant (firmware/plant: Table II motors with static
// friction, slip growing with wheel acceleration, 3744-tick encoders, 200 Hz IMU with gyro noise
// and bias random walk). The plant's pose is the exact ground truth, placed at the start pose.
// Per step: advance the plant on the last duties, read its sensors, run one firmware tick (its
// clock now at the end of the step), apply the new duties.
#include <memory>

#include "firmware/control/firmware.hpp"
#include "firmware/plant/plant.hpp"
#include "sim/robot.hpp"

namespace botlab::sim {

class FirmwareRobot : public SimulatedRobot {
 public:
  FirmwareRobot(const plant::PlantParams& plant_params, const firmware::FirmwareParams& firmware_params,
                const firmware::CalibrationRecord& calibration, const Pose2D& start, uint64_t seed);

  void on_timesync(const mbot_lcm_msgs::timestamp_t& msg) override { firmware_.on_timesync(msg); }
  void on_velocity_command(const mbot_lcm_msgs::twist2D_t& msg) override { firmware_.on_body_velocity_command(msg); }
  void step(double dt) override;
  const RobotTelemetry& telemetry() const override { return telemetry_; }
  Pose2D true_pose() const override;
  void set_true_pose(const Pose2D& pose) override;

  firmware::Firmware& firmware() { return firmware_; }
  const plant::Plant& plant() const { return plant_; }

 private:
  plant::Plant plant_;
  firmware::Firmware firmware_;
  RobotTelemetry telemetry_;
};

/// Firmware geometry from the robot model (urdf).
firmware::Geometry firmware_geometry();

}  // namespace botlab::sim
