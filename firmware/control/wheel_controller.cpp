#include "firmware/control/wheel_controller.hpp"

#include <algorithm>
#include <cmath>

namespace botlab::firmware {

double LowPass::update(double x, double dt) {
  if (!std::isfinite(x)) return y_;
  if (!(cutoff_hz_ > 0.0) || !primed_) {
    y_ = x;
    primed_ = true;
    return y_;
  }
  if (!(dt > 0.0)) return y_;
  const double rc = 1.0 / (2.0 * 3.14159265358979323846 * cutoff_hz_);
  y_ += (dt / (rc + dt)) * (x - y_);
  return y_;
}

double slew_limit(double previous, double target, double max_step) {
  double out = target;
  if (max_step > 0.0) out = std::clamp(target, previous - max_step, previous + max_step);
  return std::clamp(out, -1.0, 1.0);
}

WheelController::WheelController(int motor, const WheelControllerConfig& config)
    : motor_(motor), config_(config), pid_(config.gains), filter_(config.speed_filter_hz) {}

double WheelController::update(double setpoint, double measured_speed, const CalibrationRecord& calibration,
                               double dt) {
  const double speed = filter_.update(measured_speed, dt);
  if (!std::isfinite(setpoint)) setpoint = 0.0;
  double target = 0.0;
  if (setpoint == 0.0) {
    // A zero set-point means stop: no feed-forward, no integrator creep against static friction.
    pid_.reset();
    last_ff_ = last_fb_ = 0.0;
  } else {
    last_ff_ = calibration.feedforward(motor_, setpoint);  // eq. 1
    last_fb_ = pid_.update(setpoint, speed, dt);             // eq. 11, clamped
    target = last_ff_ + last_fb_;                            // eq. 12
  }
  last_duty_ = slew_limit(last_duty_, target, config_.pwm_slew_per_tick);
  return last_duty_;
}

void WheelController::reset(double duty) {
  pid_.reset();
  last_duty_ = duty;
  last_ff_ = last_fb_ = 0.0;
}

}  // namespace botlab::firmware
