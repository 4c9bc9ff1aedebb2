#pragma once
// A PID controller with a clamped output and a clamped integral (no wind-up). The derivative acts
// on the measurement, not the error, so set-point steps do not kick the output.

namespace botlab::firmware {

struct PidGains {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double output_limit = 1.0;  // |output| <= output_limit; the integral term is held within it too
};

class Pid {
 public:
  Pid() = default;
  explicit Pid(const PidGains& gains) : gains_(gains) {}
  void set_gains(const PidGains& gains) { gains_ = gains; }
  const PidGains& gains() const { return gains_; }

  /// One update with the measured interval dt (s); dt <= 0 returns the last output unchanged.
  double update(double setpoint, double measurement, double dt);
  void reset();
  double integral_term() const { return gains_.ki * integral_; }
  double last_output() const { return output_; }

 private:
  PidGains gains_;
  double integral_ = 0.0;
  double last_measurement_ = 0.0;
  bool has_last_ = false;
  double output_ = 0.0;
};

}  // namespace botlab::firmware
