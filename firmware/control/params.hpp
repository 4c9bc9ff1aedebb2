#pragma once
// Parameters of the firmware control logic, with the report's defaults (Table IV gains, 0.05 PWM
// slew per tick). visit() names every field for botlab::params (config section `firmware`,
// subsection `control`); the struct itself depends on nothing.
#include <cstdint>

namespace botlab::firmware {

struct WheelLoopParams {
  double kp_left = 0.11, ki_left = 0.10, kd_left = 0.001;    // Table IV, left wheel
  double kp_right = 0.12, ki_right = 0.09, kd_right = 0.001;  // Table IV, right wheel
  double feedback_limit = 0.25;     // |u_fb| clamp (duty)
  double pwm_slew_per_tick = 0.05;  // max |duty change| per control tick
  double speed_filter_hz = 25.0;    // first-order low-pass cut-off on measured wheel speed
  template <class V>
  void visit(V& v) {
    v("kp_left", kp_left, "left wheel speed PID Kp (duty per rad/s)");
    v("ki_left", ki_left, "left wheel speed PID Ki");
    v("kd_left", kd_left, "left wheel speed PID Kd");
    v("kp_right", kp_right, "right wheel speed PID Kp (duty per rad/s)");
    v("ki_right", ki_right, "right wheel speed PID Ki");
    v("kd_right", kd_right, "right wheel speed PID Kd");
    v("feedback_limit", feedback_limit, "clamp on the feedback duty |u_fb|");
    v("pwm_slew_per_tick", pwm_slew_per_tick, "largest duty change per control tick");
    v("speed_filter_hz", speed_filter_hz, "low-pass cut-off on measured wheel speed (Hz)");
  }
};

struct BodyLoopParams {
  double kp_linear = 0.0, ki_linear = 0.0, kd_linear = 0.0;     // report tunes only the angular loop
  double kp_angular = 0.12, ki_angular = 0.0, kd_angular = 0.0;  // Table IV, angular velocity
  double linear_correction_limit = 0.2;   // m/s
  double angular_correction_limit = 1.0;  // rad/s
  template <class V>
  void visit(V& v) {
    v("kp_linear", kp_linear, "body linear velocity PID Kp (eq. 9)");
    v("ki_linear", ki_linear, "body linear velocity PID Ki");
    v("kd_linear", kd_linear, "body linear velocity PID Kd");
    v("kp_angular", kp_angular, "body angular velocity PID Kp (eq. 10)");
    v("ki_angular", ki_angular, "body angular velocity PID Ki");
    v("kd_angular", kd_angular, "body angular velocity PID Kd");
    v("linear_correction_limit", linear_correction_limit, "clamp on the linear correction (m/s)");
    v("angular_correction_limit", angular_correction_limit, "clamp on the angular correction (rad/s)");
  }
};

struct OdometryParams {
  bool use_gyrodometry = true;
  double gyrodometry_threshold = 0.0002;  // rad per tick: use the gyro's dtheta when it differs by more
  template <class V>
  void visit(V& v) {
    v("use_gyrodometry", use_gyrodometry, "fuse the gyro heading (eqs. 5-6)");
    v("gyrodometry_threshold", gyrodometry_threshold,
      "rad per tick: take the gyro's heading change when it differs from the encoders' by more");
  }
};

struct FirmwareParams {
  WheelLoopParams wheel;
  BodyLoopParams body;
  OdometryParams odometry;
  double timesync_timeout_s = 1.0;  // no timesync for longer: motors 0, commands ignored
  double command_timeout_s = 0.5;   // no command for longer: stop (0 disables)
  double max_wheel_speed = 20.0;    // rad/s clamp on wheel set-points
  template <class V>
  void visit(V& v) {
    v.section("wheel", wheel);
    v.section("body", body);
    v.section("odometry", odometry);
    v("timesync_timeout_s", timesync_timeout_s, "stop and ignore commands after this long without a timesync");
    v("command_timeout_s", command_timeout_s, "stop after this long without a command (0 disables)");
    v("max_wheel_speed", max_wheel_speed, "clamp on wheel speed set-points (rad/s)");
  }
};

}  // namespace botlab::firmware
