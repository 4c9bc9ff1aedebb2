#pragma once
// One wheel's speed controller (report eqs. 1, 11-12): feed-forward duty from the calibration plus
// a PID on the speed error of the low-pass-filtered measured speed, the feedback term clamped, the
// total clamped to [-1, 1] and its change per tick capped (acceleration limit of §III.A.3).
#include "firmware/control/calibration.hpp"
#include "firmware/control/pid.hpp"

namespace botlab::firmware {

struct WheelControllerConfig {
  PidGains gains;                   // output_limit = the feedback clamp
  double pwm_slew_per_tick = 0.05;  // <= 0 disables the cap
  double speed_filter_hz = 25.0;    // <= 0 disables the filter
};

/// First-order low-pass filter y += a (x - y), a = dt / (RC + dt), RC = 1 / (2 pi fc).
class LowPass {
 public:
  explicit LowPass(double cutoff_hz = 0.0) : cutoff_hz_(cutoff_hz) {}
  double update(double x, double dt);
  void reset(double value = 0.0) { y_ = value, primed_ = false; }
  double value() const { return y_; }

 private:
  double cutoff_hz_;
  double y_ = 0.0;
  bool primed_ = false;
};

class WheelController {
 public:
  WheelController() = default;
  WheelController(int motor, const WheelControllerConfig& config);

  /// Filters the measured speed, returns the duty for this tick (motor frame, before polarity).
  double update(double setpoint, double measured_speed, const CalibrationRecord& calibration, double dt);
  /// Clears the PID state and the slew memory (duty restarts from `duty`).
  void reset(double duty = 0.0);

  double filtered_speed() const { return filter_.value(); }
  double last_feedforward() const { return last_ff_; }
  double last_feedback() const { return last_fb_; }
  double last_duty() const { return last_duty_; }

 private:
  int motor_ = 0;
  WheelControllerConfig config_;
  Pid pid_;
  LowPass filter_;
  double last_duty_ = 0.0;
  double last_ff_ = 0.0;
  double last_fb_ = 0.0;
};

/// Moves `previous` toward `target` by at most `max_step`, clamped to [-1, 1].
double slew_limit(double previous, double target, double max_step);

}  // namespace botlab::firmware
