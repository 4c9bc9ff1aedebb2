#pragma once
// The MBot Classic's motors, wheels, encoders and IMU as a plant model, for the firmware emulator
// and the simulator. Everything random comes from one seeded Rng: a given seed and input sequence
// give the same run, bit for bit.
//
// Motors (per wheel, in the motor's own frame, d = wiring * duty): a first-order response to duty
// around the static model of report eq. 1 with the Table II values (unequal wheels, separate
// slopes and intercepts per direction):
//   moving forward:  dw/dt = ((d - itrcpt_pos)/slope_pos - w) / tau
//   moving backward: dw/dt = ((d - itrcpt_neg)/slope_neg - w) / tau
// A stopped wheel stays stopped (static friction) until d > itrcpt_pos or d < itrcpt_neg; a wheel
// slowing through zero sticks there. The steady state is therefore exactly duty = m v + b, which
// calibration must recover.
// Wheels: mirror-mounted (positive left-motor rotation drives forward, positive right-motor
// rotation drives backward), true radius = nominal * radius_scale, and each wheel slips by a
// fraction growing with its angular acceleration, s = min(max_slip, slip_per_wheel_accel*|dw/dt|):
// the ground moves by (1 - s) of the rim. The encoders see the wheel, not the ground.
// Encoders: floor(wheel angle * ticks_per_rev / 2pi) * encoder wiring (mirror-mounted polarity:
// with +1 wiring, forward motion counts left up and right down).
// IMU at imu_rate_hz: gyro = true body rate + bias + white noise, the bias a random walk; accel =
// body-frame specific force (forward, lateral, 9.81 up) + white noise; held between samples.
// Ground truth: the body pose integrated exactly (arc per sub-step) from the true ground motion.
#include <array>
#include <cstdint>

#include "firmware/control/firmware.hpp"
#include "firmware/plant/rng.hpp"

namespace botlab::plant {

struct MotorModel {
  double slope_pos = 0.07, itrcpt_pos = 0.07, slope_neg = 0.07, itrcpt_neg = -0.07;
};

struct PlantParams {
  // geometry (nominal; host programs take them from the robot model)
  double wheel_radius = 0.04185;
  double track_width = 0.15572;
  double ticks_per_rev = 3744.0;
  // motors: report Table II means
  double left_slope_pos = 0.071, left_itrcpt_pos = 0.065, left_slope_neg = 0.066, left_itrcpt_neg = -0.070;
  double right_slope_pos = 0.065, right_itrcpt_pos = 0.071, right_slope_neg = 0.067, right_itrcpt_neg = -0.070;
  double motor_time_constant = 0.03;  // s
  int left_motor_wiring = 1, right_motor_wiring = 1;      // -1: motor leads swapped
  int left_encoder_wiring = 1, right_encoder_wiring = 1;  // -1: encoder channels swapped
  // wheels and ground
  double left_radius_scale = 1.0, right_radius_scale = 1.0;  // true radius / nominal
  double track_scale = 1.0;            // effective track / nominal (tyre scrub when turning)
  double slip_per_wheel_accel = 0.002;  // slip fraction per rad/s^2 of wheel angular acceleration
  double max_slip = 0.5;
  // IMU
  double imu_rate_hz = 200.0;
  double gyro_noise_std = 0.003;      // rad/s per sample
  double gyro_bias_initial = 0.002;   // rad/s, initial z bias
  double gyro_bias_walk = 0.0005;     // rad/s per sqrt(s)
  double accel_noise_std = 0.05;      // m/s^2 per sample
  // power and integration
  double battery_volts = 11.1;
  double substep_s = 0.0005;  // largest integration step

  MotorModel left_motor() const { return {left_slope_pos, left_itrcpt_pos, left_slope_neg, left_itrcpt_neg}; }
  MotorModel right_motor() const { return {right_slope_pos, right_itrcpt_pos, right_slope_neg, right_itrcpt_neg}; }

  template <class V>
  void visit(V& v) {
    v("wheel_radius", wheel_radius, "nominal wheel radius (m)");
    v("track_width", track_width, "nominal track width (m)");
    v("ticks_per_rev", ticks_per_rev, "encoder counts per wheel revolution");
    v("left_slope_pos", left_slope_pos, "left motor duty per rad/s, forward (Table II)");
    v("left_itrcpt_pos", left_itrcpt_pos, "left motor breakaway duty, forward");
    v("left_slope_neg", left_slope_neg, "left motor duty per rad/s, backward");
    v("left_itrcpt_neg", left_itrcpt_neg, "left motor breakaway duty, backward (<= 0)");
    v("right_slope_pos", right_slope_pos, "right motor duty per rad/s, positive rotation");
    v("right_itrcpt_pos", right_itrcpt_pos, "right motor breakaway duty, positive rotation");
    v("right_slope_neg", right_slope_neg, "right motor duty per rad/s, negative rotation");
    v("right_itrcpt_neg", right_itrcpt_neg, "right motor breakaway duty, negative rotation (<= 0)");
    v("motor_time_constant", motor_time_constant, "first-order motor time constant (s)");
    v("left_motor_wiring", left_motor_wiring, "+1 or -1: left motor lead polarity");
    v("right_motor_wiring", right_motor_wiring, "+1 or -1: right motor lead polarity");
    v("left_encoder_wiring", left_encoder_wiring, "+1 or -1: left encoder polarity");
    v("right_encoder_wiring", right_encoder_wiring, "+1 or -1: right encoder polarity");
    v("left_radius_scale", left_radius_scale, "true left wheel radius / nominal");
    v("right_radius_scale", right_radius_scale, "true right wheel radius / nominal");
    v("track_scale", track_scale, "effective track width / nominal");
    v("slip_per_wheel_accel", slip_per_wheel_accel, "slip fraction per rad/s^2 of wheel acceleration");
    v("max_slip", max_slip, "largest slip fraction");
    v("imu_rate_hz", imu_rate_hz, "IMU sample rate (Hz)");
    v("gyro_noise_std", gyro_noise_std, "gyro white noise per sample (rad/s)");
    v("gyro_bias_initial", gyro_bias_initial, "initial gyro z bias (rad/s)");
    v("gyro_bias_walk", gyro_bias_walk, "gyro bias random walk (rad/s per sqrt s)");
    v("accel_noise_std", accel_noise_std, "accelerometer white noise per sample (m/s^2)");
    v("battery_volts", battery_volts, "battery voltage reported on analog channel 3");
    v("substep_s", substep_s, "largest integration step (s)");
  }
};

struct BodyPose {
  double x = 0.0, y = 0.0, theta = 0.0;  // theta unwrapped (continuous)
};

struct PlantState {
  double time_s = 0.0;
  BodyPose pose;                             // ground truth
  double vx = 0.0, wz = 0.0;                 // true body twist (ground motion)
  std::array<double, 2> wheel_speed{};       // rad/s, motor frame, rim (what encoders see)
  std::array<double, 2> wheel_angle{};       // rad, motor frame
  std::array<double, 2> slip{};              // current slip fraction per wheel
  double gyro_bias_z = 0.0;
};

class Plant {
 public:
  explicit Plant(const PlantParams& params = {}, uint64_t seed = 1);

  /// Duty per motor slot as the board's H-bridges get it (firmware HardwareOutputs); held.
  void set_duty(const std::array<float, 3>& duty);
  /// Advances the physics by dt seconds (in sub-steps of at most params.substep_s).
  void advance(double dt);
  /// Raw encoder counts, the latest IMU sample and the battery voltage, as the firmware reads them.
  firmware::HardwareInputs hardware_inputs() const;

  const PlantState& state() const { return state_; }
  const PlantParams& params() const { return params_; }
  /// Moves the robot (ground truth) without touching wheels or sensors, e.g. a simulator
  /// resolving a collision or placing the robot.
  void set_pose(const BodyPose& pose) { state_.pose = pose; }

 private:
  void substep(double h);
  void sample_imu(double accel_forward);

  PlantParams params_;
  Rng rng_;
  PlantState state_;
  std::array<float, 3> duty_{};
  double next_imu_time_ = 0.0;
  double last_imu_time_ = 0.0;
  firmware::ImuReading imu_;
  double accel_forward_ = 0.0;
};

}  // namespace botlab::plant
