#include "sim/robot.hpp"

#include <cmath>

namespace botlab::sim {

IdealRobot::IdealRobot(const Pose2D& start, double time_constant_s) : pose_(start), start_(start), tau_(time_constant_s) {}

void IdealRobot::on_timesync(const mbot_lcm_msgs::timestamp_t& msg) {
  synced_ = true;
  // Two's-complement wrap (as the firmware does): a hostile stamp must not overflow.
  offset_us_ = static_cast<int64_t>(static_cast<uint64_t>(msg.utime) - static_cast<uint64_t>(clock_us_));
}

void IdealRobot::on_velocity_command(const mbot_lcm_msgs::twist2D_t& msg) {
  if (!synced_ || !std::isfinite(msg.vx) || !std::isfinite(msg.wz)) return;
  v_cmd_ = msg.vx;
  w_cmd_ = msg.wz;
}

void IdealRobot::step(double dt) {
  clock_us_ += static_cast<int64_t>(std::llround(dt * 1e6));
  const double a = tau_ > 0.0 ? 1.0 - std::exp(-dt / tau_) : 1.0;
  v_ += a * (v_cmd_ - v_);
  w_ += a * (w_cmd_ - w_);
  const double mid = pose_.theta + 0.5 * w_ * dt;
  pose_.x += v_ * std::cos(mid) * dt;
  pose_.y += v_ * std::sin(mid) * dt;
  pose_.theta = wrap_angle(pose_.theta + w_ * dt);
  odom_ = relative(start_, pose_);
  telemetry_.valid = synced_;
  const int64_t host = static_cast<int64_t>(static_cast<uint64_t>(clock_us_) + static_cast<uint64_t>(offset_us_));
  telemetry_.odometry.utime = host;
  telemetry_.odometry.x = static_cast<float>(odom_.x);
  telemetry_.odometry.y = static_cast<float>(odom_.y);
  telemetry_.odometry.theta = static_cast<float>(odom_.theta);
  telemetry_.vel.utime = host;
  telemetry_.vel.vx = static_cast<float>(v_);
  telemetry_.vel.wz = static_cast<float>(w_);
  telemetry_.imu.utime = host;
  telemetry_.imu.gyro[2] = static_cast<float>(w_);
  telemetry_.imu.accel[2] = 9.81f;
  telemetry_.encoders.utime = host;
  telemetry_.encoders.delta_time = static_cast<int32_t>(std::llround(dt * 1e6));
}

}  // namespace botlab::sim
