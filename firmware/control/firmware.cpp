#include "firmware/control/firmware.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace botlab::firmware {

namespace {
WheelControllerConfig wheel_config(const WheelLoopParams& p, bool left) {
  WheelControllerConfig c;
  c.gains.kp = left ? p.kp_left : p.kp_right;
  c.gains.ki = left ? p.ki_left : p.ki_right;
  c.gains.kd = left ? p.kd_left : p.kd_right;
  c.gains.output_limit = p.feedback_limit;
  c.pwm_slew_per_tick = p.pwm_slew_per_tick;
  c.speed_filter_hz = p.speed_filter_hz;
  return c;
}
float finite_or_zero(float v) { return std::isfinite(v) ? v : 0.0f; }
// Two's-complement wrapping arithmetic: counters and stamps from the wire may be anything.
int64_t wrap_sub(int64_t a, int64_t b) {
  return static_cast<int64_t>(static_cast<uint64_t>(a) - static_cast<uint64_t>(b));
}
int64_t apply_polarity(int64_t v, int32_t polarity) { return polarity < 0 ? wrap_sub(0, v) : v; }
}  // namespace

const char* to_string(DriveMode mode) {
  switch (mode) {
    case DriveMode::kStopped: return "stopped";
    case DriveMode::kBodyVelocity: return "body_velocity";
    case DriveMode::kWheelVelocity: return "wheel_velocity";
    case DriveMode::kPwm: return "pwm";
  }
  return "?";
}

Firmware::Firmware(const FirmwareParams& params, const Geometry& geometry, const CalibrationRecord& calibration)
    : params_(params),
      geometry_(geometry),
      calibration_(calibration),
      left_(kLeft, wheel_config(params.wheel, true)),
      right_(kRight, wheel_config(params.wheel, false)),
      body_linear_(PidGains{params.body.kp_linear, params.body.ki_linear, params.body.kd_linear,
                            params.body.linear_correction_limit}),
      body_angular_(PidGains{params.body.kp_angular, params.body.ki_angular, params.body.kd_angular,
                             params.body.angular_correction_limit}),
      odometry_(params.odometry.use_gyrodometry, params.odometry.gyrodometry_threshold) {
  // Heap-free: the message goes straight into the status (the RP2040 build links no allocator).
  bool ok = validate(calibration_, status_.calibration_error, sizeof status_.calibration_error);
  if (!(geometry_.wheel_radius > 0.0) || !(geometry_.track_width > 0.0) || !(geometry_.encoder_ticks_per_rev > 0.0)) {
    ok = false;
    std::snprintf(status_.calibration_error, sizeof status_.calibration_error, "%s",
                  "geometry: wheel_radius, track_width and encoder_ticks_per_rev must be > 0");
  }
  status_.calibration_ok = ok;
}

bool Firmware::commands_allowed() {
  const bool ok = status_.timesync_seen &&
                  static_cast<double>(clock_us_ - last_timesync_us_) <=
                      (params_.timesync_timeout_s + params_.timesync_grace_s) * 1e6;
  if (!ok) ++status_.commands_ignored;
  return ok;
}

void Firmware::note_command() {
  last_command_us_ = clock_us_;
  ++status_.commands_accepted;
}

void Firmware::on_timesync(const mbot_lcm_msgs::timestamp_t& msg) {
  offset_us_ = wrap_sub(msg.utime, clock_us_);
  last_timesync_us_ = clock_us_;
  if (!status_.timesync_seen) last_command_us_ = clock_us_;
  status_.timesync_seen = true;
  status_.timesync_lost = false;
  ++status_.timesyncs;
}

void Firmware::on_body_velocity_command(const mbot_lcm_msgs::twist2D_t& msg) {
  if (!commands_allowed()) return;
  if (status_.mode != DriveMode::kBodyVelocity) {
    body_linear_.reset();
    body_angular_.reset();
  }
  body_setpoint_.vx = finite_or_zero(msg.vx);
  body_setpoint_.wz = finite_or_zero(msg.wz);
  status_.mode = DriveMode::kBodyVelocity;
  note_command();
}

void Firmware::on_wheel_velocity_command(const mbot_lcm_msgs::mbot_motor_vel_t& msg) {
  if (!commands_allowed()) return;
  wheel_setpoint_.left = finite_or_zero(msg.velocity[kLeft]);
  wheel_setpoint_.right = finite_or_zero(msg.velocity[kRight]);
  status_.mode = DriveMode::kWheelVelocity;
  note_command();
}

void Firmware::on_pwm_command(const mbot_lcm_msgs::mbot_motor_pwm_t& msg) {
  if (!commands_allowed()) return;
  for (int i = 0; i < kNumMotorSlots; ++i)
    pwm_setpoint_[static_cast<std::size_t>(i)] = std::clamp(static_cast<double>(finite_or_zero(msg.pwm[i])), -1.0, 1.0);
  status_.mode = DriveMode::kPwm;
  note_command();
}

void Firmware::on_odometry_reset(const mbot_lcm_msgs::pose2D_t& msg) {
  if (!commands_allowed()) return;
  odometry_.reset(OdometryPose{finite_or_zero(msg.x), finite_or_zero(msg.y), wrap_pi(finite_or_zero(msg.theta))});
  gyro_heading_ = odometry_.pose().theta;
}

void Firmware::on_encoders_reset(const mbot_lcm_msgs::mbot_encoders_t& msg) {
  if (!commands_allowed()) return;
  for (std::size_t i = 0; i < kNumMotorSlots; ++i) tick_base_[i] = wrap_sub(last_counts_[i], msg.ticks[i]);
}

void Firmware::stop_now() {
  status_.mode = DriveMode::kStopped;
  body_setpoint_ = {};
  wheel_setpoint_ = {};
  pwm_setpoint_ = {};
  left_.reset(0.0);
  right_.reset(0.0);
  body_linear_.reset();
  body_angular_.reset();
  duty_ = {};
}

HardwareOutputs Firmware::step(const HardwareInputs& in, double dt) {
  if (!std::isfinite(dt) || dt < 0.0) dt = 0.0;
  clock_frac_us_ += dt * 1e6;
  const double whole = std::floor(clock_frac_us_);
  clock_us_ += static_cast<int64_t>(whole);
  clock_frac_us_ -= whole;
  ++status_.ticks;

  // ---- encoders: logical counts, deltas, speeds from the measured interval ----
  for (std::size_t i = 0; i < kNumMotorSlots; ++i) {
    const int64_t logical = apply_polarity(in.encoder_counts[i], calibration_.encoder_polarity[i]);
    if (!have_counts_) {
      last_counts_[i] = logical;
      tick_base_[i] = logical;
    }
    const int64_t delta = wrap_sub(logical, last_counts_[i]);
    delta_ticks_[i] = static_cast<int32_t>(std::clamp<int64_t>(delta, INT32_MIN, INT32_MAX));
    last_counts_[i] = logical;
    raw_speed_[i] = dt > 0.0 ? ticks_to_radians(static_cast<double>(delta), geometry_) / dt : 0.0;
  }
  have_counts_ = true;

  // ---- safety ----
  if (status_.timesync_seen && !status_.timesync_lost &&
      static_cast<double>(clock_us_ - last_timesync_us_) >
          (params_.timesync_timeout_s + params_.timesync_grace_s) * 1e6) {
    status_.timesync_lost = true;
    ++status_.timesync_losses;
    stop_now();
  }
  if (status_.mode != DriveMode::kStopped && params_.command_timeout_s > 0.0 &&
      static_cast<double>(clock_us_ - last_command_us_) > params_.command_timeout_s * 1e6) {
    ++status_.command_timeouts;
    stop_now();
  }
  const bool may_drive = status_.calibration_ok && status_.timesync_seen && !status_.timesync_lost;
  if (!may_drive && status_.mode != DriveMode::kStopped) stop_now();

  // ---- control ----
  double ul = 0.0, ur = 0.0;
  WheelSpeeds wheel_sp{};
  const BodyTwist measured = wheels_to_body(WheelSpeeds{left_.filtered_speed(), right_.filtered_speed()}, geometry_);
  switch (status_.mode) {
    case DriveMode::kBodyVelocity: {
      BodyTwist sp = body_setpoint_;
      if (sp.vx != 0.0 || sp.wz != 0.0) {
        sp.vx += body_linear_.update(body_setpoint_.vx, measured.vx, dt);   // eq. 9
        sp.wz += body_angular_.update(body_setpoint_.wz, measured.wz, dt);  // eq. 10
        wheel_sp = body_to_wheels(sp, geometry_);
      } else {
        body_linear_.reset();
        body_angular_.reset();
      }
      break;
    }
    case DriveMode::kWheelVelocity: wheel_sp = wheel_setpoint_; break;
    default: break;
  }
  const double lim = params_.max_wheel_speed;
  wheel_sp.left = std::clamp(wheel_sp.left, -lim, lim);
  wheel_sp.right = std::clamp(wheel_sp.right, -lim, lim);
  switch (status_.mode) {
    case DriveMode::kBodyVelocity:
    case DriveMode::kWheelVelocity:
      ul = left_.update(wheel_sp.left, raw_speed_[kLeft], calibration_, dt);
      ur = right_.update(wheel_sp.right, raw_speed_[kRight], calibration_, dt);
      break;
    case DriveMode::kPwm:
      ul = pwm_setpoint_[kLeft];
      ur = pwm_setpoint_[kRight];
      left_.update(0.0, raw_speed_[kLeft], calibration_, dt);
      right_.update(0.0, raw_speed_[kRight], calibration_, dt);
      left_.reset(ul);
      right_.reset(ur);
      break;
    case DriveMode::kStopped:
      left_.update(0.0, raw_speed_[kLeft], calibration_, dt);
      right_.update(0.0, raw_speed_[kRight], calibration_, dt);
      left_.reset(0.0);
      right_.reset(0.0);
      break;
  }
  duty_ = {ul, ur, 0.0};

  // ---- odometry and gyrodometry ----
  measured_body_ = wheels_to_body(WheelSpeeds{raw_speed_[kLeft], raw_speed_[kRight]}, geometry_);
  const double gyro_dtheta = in.imu.valid ? static_cast<double>(in.imu.gyro[2]) * dt : 0.0;
  odometry_.update(measured_body_.vx, measured_body_.wz, gyro_dtheta, in.imu.valid, dt);
  if (in.imu.valid && std::isfinite(gyro_dtheta)) gyro_heading_ = wrap_pi(gyro_heading_ + gyro_dtheta);

  HardwareOutputs out;
  for (std::size_t i = 0; i < kNumMotorSlots; ++i)
    out.duty[i] = static_cast<float>(std::clamp(duty_[i], -1.0, 1.0) * calibration_.motor_polarity[i]);
  if (!may_drive) out.duty = {};
  fill_telemetry(in, dt);
  return out;
}

void Firmware::fill_telemetry(const HardwareInputs& in, double dt) {
  Telemetry& t = telemetry_;
  t.valid = status_.timesync_seen;
  const int64_t utime = host_time_us();

  t.encoders.utime = utime;
  for (std::size_t i = 0; i < kNumMotorSlots; ++i) {
    t.encoders.ticks[i] = wrap_sub(last_counts_[i], tick_base_[i]);
    t.encoders.delta_ticks[i] = delta_ticks_[i];
  }
  t.encoders.delta_time = static_cast<int32_t>(std::clamp(std::llround(dt * 1e6), 0LL, static_cast<long long>(INT32_MAX)));

  const OdometryPose& p = odometry_.pose();
  t.odometry.utime = utime;
  t.odometry.x = static_cast<float>(p.x);
  t.odometry.y = static_cast<float>(p.y);
  t.odometry.theta = static_cast<float>(p.theta);

  t.imu.utime = utime;
  for (int i = 0; i < 3; ++i) {
    t.imu.gyro[i] = in.imu.valid ? finite_or_zero(in.imu.gyro[static_cast<std::size_t>(i)]) : 0.0f;
    t.imu.accel[i] = in.imu.valid ? finite_or_zero(in.imu.accel[static_cast<std::size_t>(i)]) : 0.0f;
    t.imu.mag[i] = 0.0f;
  }
  t.imu.angles_rpy[0] = 0.0f;
  t.imu.angles_rpy[1] = 0.0f;
  t.imu.angles_rpy[2] = static_cast<float>(gyro_heading_);
  t.imu.angles_quat[0] = static_cast<float>(std::cos(0.5 * gyro_heading_));
  t.imu.angles_quat[1] = 0.0f;
  t.imu.angles_quat[2] = 0.0f;
  t.imu.angles_quat[3] = static_cast<float>(std::sin(0.5 * gyro_heading_));
  t.imu.temp = 25.0f;

  const BodyTwist filtered = wheels_to_body(WheelSpeeds{left_.filtered_speed(), right_.filtered_speed()}, geometry_);
  t.vel.utime = utime;
  t.vel.vx = static_cast<float>(filtered.vx);
  t.vel.vy = 0.0f;
  t.vel.wz = static_cast<float>(filtered.wz);

  t.motor_vel.utime = utime;
  t.motor_vel.velocity[kLeft] = static_cast<float>(left_.filtered_speed());
  t.motor_vel.velocity[kRight] = static_cast<float>(right_.filtered_speed());
  t.motor_vel.velocity[2] = 0.0f;

  t.motor_pwm.utime = utime;
  for (std::size_t i = 0; i < kNumMotorSlots; ++i) t.motor_pwm.pwm[i] = static_cast<float>(duty_[i]);

  t.analog.utime = utime;
  const float volts = finite_or_zero(in.battery_volts);
  for (int i = 0; i < 4; ++i) {
    t.analog.volts[i] = i == 3 ? volts : 0.0f;
    // 12-bit ADC at 3.3 V behind a 1:5 divider on the battery channel.
    t.analog.raw[i] = i == 3 ? static_cast<int16_t>(std::clamp(std::lround(volts / 5.0f / 3.3f * 4095.0f), 0L, 4095L)) : 0;
  }
}

}  // namespace botlab::firmware
