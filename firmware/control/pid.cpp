#include "firmware/control/pid.hpp"

#include <algorithm>
#include <cmath>

namespace botlab::firmware {

double Pid::update(double setpoint, double measurement, double dt) {
  if (!(dt > 0.0) || !std::isfinite(setpoint) || !std::isfinite(measurement)) return output_;
  const double limit = std::max(0.0, gains_.output_limit);
  const double error = setpoint - measurement;
  if (gains_.ki != 0.0) {
    integral_ += error * dt;
    const double max_integral = limit / std::abs(gains_.ki);
    integral_ = std::clamp(integral_, -max_integral, max_integral);
  } else {
    integral_ = 0.0;
  }
  double derivative = 0.0;
  if (has_last_) derivative = -(measurement - last_measurement_) / dt;
  last_measurement_ = measurement;
  has_last_ = true;
  output_ = std::clamp(gains_.kp * error + gains_.ki * integral_ + gains_.kd * derivative, -limit, limit);
  return output_;
}

void Pid::reset() {
  integral_ = 0.0;
  has_last_ = false;
  output_ = 0.0;
}

}  // namespace botlab::firmware
