#include "firmware/plant/plant.hpp"

#include <algorithm>
#include <cmath>

namespace botlab::plant {

namespace {
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

// Advances one motor over h: returns the new speed, adds the angle turned to `angle`.
double advance_motor(const MotorModel& m, double duty, double w, double tau, double h, double& angle) {
  if (w == 0.0) {
    if (duty > m.itrcpt_pos) {
      w = +0.0;  // breaks away forward
    } else if (duty < m.itrcpt_neg) {
      w = -0.0;
    } else {
      return 0.0;  // static friction holds it
    }
  }
  const bool forward = std::signbit(w) ? false : true;
  const double target = forward ? (duty - m.itrcpt_pos) / std::max(1e-9, m.slope_pos)
                                : (duty - m.itrcpt_neg) / std::max(1e-9, m.slope_neg);
  const double decay = tau > 0.0 ? std::exp(-h / tau) : 0.0;
  double w_new = target + (w - target) * decay;
  double turned = target * h + (w - target) * (tau > 0.0 ? tau * (1.0 - decay) : 0.0);
  if ((forward && w_new <= 0.0) || (!forward && w_new >= 0.0)) {
    // Slowed through zero within the step: sticks at zero; it turned about half the step's way.
    w_new = 0.0;
    turned = 0.5 * w * h;
    if ((forward && turned < 0.0) || (!forward && turned > 0.0)) turned = 0.0;
  }
  angle += turned;
  return w_new;
}
}  // namespace

Plant::Plant(const PlantParams& params, uint64_t seed) : params_(params), rng_(seed) {
  state_.gyro_bias_z = params_.gyro_bias_initial;
  next_imu_time_ = 0.0;
}

void Plant::set_duty(const std::array<float, 3>& duty) {
  for (std::size_t i = 0; i < 3; ++i) duty_[i] = std::isfinite(duty[i]) ? std::clamp(duty[i], -1.0f, 1.0f) : 0.0f;
}

void Plant::advance(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return;
  const double max_h = params_.substep_s > 0.0 ? params_.substep_s : 0.0005;
  const int n = std::max(1, static_cast<int>(std::ceil(dt / max_h - 1e-9)));
  const double h = dt / n;
  for (int i = 0; i < n; ++i) substep(h);
}

void Plant::substep(double h) {
  const MotorModel motors[2] = {params_.left_motor(), params_.right_motor()};
  const int wiring[2] = {params_.left_motor_wiring >= 0 ? 1 : -1, params_.right_motor_wiring >= 0 ? 1 : -1};
  const double radius_scale[2] = {params_.left_radius_scale, params_.right_radius_scale};
  double ground[2];  // forward-positive ground speed of each wheel's contact (m/s), mean over h
  const double vx_before = state_.vx;
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double w0 = state_.wheel_speed[k];
    const double a0 = state_.wheel_angle[k];
    double angle = a0;
    const double w1 = advance_motor(motors[i], wiring[i] * static_cast<double>(duty_[k]), w0,
                                    params_.motor_time_constant, h, angle);
    const double accel = (w1 - w0) / h;
    state_.slip[k] = std::min(std::max(0.0, params_.max_slip), std::abs(params_.slip_per_wheel_accel * accel));
    state_.wheel_speed[k] = w1;
    state_.wheel_angle[k] = angle;
    const double rim = (angle - a0) / h * params_.wheel_radius * radius_scale[i];  // motor frame
    const double forward = i == 0 ? rim : -rim;  // mirror-mounted right wheel
    ground[i] = forward * (1.0 - state_.slip[k]);
  }
  const double track = params_.track_width * params_.track_scale;
  const double v = 0.5 * (ground[0] + ground[1]);
  const double w = (ground[1] - ground[0]) / track;
  // Exact arc over the sub-step.
  BodyPose& p = state_.pose;
  const double dth = w * h;
  if (std::abs(dth) > 1e-12) {
    const double rr = v / w;
    p.x += rr * (std::sin(p.theta + dth) - std::sin(p.theta));
    p.y += -rr * (std::cos(p.theta + dth) - std::cos(p.theta));
  } else {
    p.x += v * h * std::cos(p.theta + 0.5 * dth);
    p.y += v * h * std::sin(p.theta + 0.5 * dth);
  }
  p.theta += dth;
  state_.vx = v;
  state_.wz = w;
  accel_forward_ = (v - vx_before) / h;
  state_.time_s += h;
  // Gyro bias random walk, continuous in time.
  state_.gyro_bias_z += params_.gyro_bias_walk * std::sqrt(h) * rng_.normal();
  if (params_.imu_rate_hz > 0.0 && state_.time_s + 1e-12 >= next_imu_time_) {
    sample_imu(accel_forward_);
    next_imu_time_ += 1.0 / params_.imu_rate_hz;
    if (next_imu_time_ < state_.time_s) next_imu_time_ = state_.time_s + 1.0 / params_.imu_rate_hz;
  }
}

void Plant::sample_imu(double accel_forward) {
  const double gn = params_.gyro_noise_std;
  const double an = params_.accel_noise_std;
  imu_.gyro[0] = static_cast<float>(gn * rng_.normal());
  imu_.gyro[1] = static_cast<float>(gn * rng_.normal());
  imu_.gyro[2] = static_cast<float>(state_.wz + state_.gyro_bias_z + gn * rng_.normal());
  imu_.accel[0] = static_cast<float>(accel_forward + an * rng_.normal());
  imu_.accel[1] = static_cast<float>(state_.vx * state_.wz + an * rng_.normal());
  imu_.accel[2] = static_cast<float>(9.81 + an * rng_.normal());
  imu_.valid = true;
  ++imu_.sequence;
  last_imu_time_ = state_.time_s;
}

firmware::HardwareInputs Plant::hardware_inputs() const {
  firmware::HardwareInputs in;
  const int enc_wiring[2] = {params_.left_encoder_wiring >= 0 ? 1 : -1, params_.right_encoder_wiring >= 0 ? 1 : -1};
  for (std::size_t i = 0; i < 2; ++i) {
    const double ticks = std::floor(state_.wheel_angle[i] * params_.ticks_per_rev / kTwoPi);
    in.encoder_counts[i] = static_cast<int64_t>(ticks) * enc_wiring[i];
  }
  in.encoder_counts[2] = 0;
  in.imu = imu_;
  in.battery_volts = static_cast<float>(params_.battery_volts);
  return in;
}

}  // namespace botlab::plant
