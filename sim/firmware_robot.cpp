#include "sim/firmware_robot.hpp"

#include "common/robot_model.hpp"

namespace botlab::sim {

firmware::Geometry firmware_geometry() {
  const RobotModel& m = default_robot_model();
  firmware::Geometry g;
  g.wheel_radius = m.wheel_radius;
  g.track_width = m.track_width;
  return g;
}

FirmwareRobot::FirmwareRobot(const plant::PlantParams& plant_params, const firmware::FirmwareParams& firmware_params,
                             const firmware::CalibrationRecord& calibration, const Pose2D& start, uint64_t seed)
    : plant_(plant_params, seed), firmware_(firmware_params, firmware_geometry(), calibration) {
  plant_.set_pose({start.x, start.y, start.theta});
}

void FirmwareRobot::step(double dt) {
  // The plant runs the interval on the duties of the last tick; the tick that ends it reads the
  // sensors at its own clock (t + dt), so every stamp the firmware puts on its telemetry is the
  // time its sample was taken. Reading them before the advance made odometry one step (4.5 ms)
  // late against the lidar and TRUE_POSE, a heading error proportional to the turn rate.
  plant_.advance(dt);
  const firmware::HardwareOutputs out = firmware_.step(plant_.hardware_inputs(), dt);
  plant_.set_duty(out.duty);
  const firmware::Telemetry& t = firmware_.telemetry();
  telemetry_.valid = t.valid;
  if (t.valid) {
    telemetry_.encoders = t.encoders;
    telemetry_.odometry = t.odometry;
    telemetry_.imu = t.imu;
    telemetry_.vel = t.vel;
  }
}

Pose2D FirmwareRobot::true_pose() const {
  const auto& p = plant_.state().pose;
  return {p.x, p.y, wrap_angle(p.theta)};
}

void FirmwareRobot::set_true_pose(const Pose2D& pose) {
  const auto& p = plant_.state().pose;
  // Keep the plant's heading continuous (it is unwrapped).
  plant_.set_pose({pose.x, pose.y, p.theta + angle_diff(pose.theta, p.theta)});
}

}  // namespace botlab::sim
