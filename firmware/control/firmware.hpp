#pragma once
// The MBot Classic motor board's control logic, portable: no OS calls, no heap, fixed-size state.
// One step(inputs, dt) per control tick (nominally 220 Hz) against a small hardware interface
// (raw encoder counts and the latest IMU sample in, a duty per motor slot out).
//
// Commands arrive between ticks through the on_*() calls (decoded topic payloads; the serial
// framing lives in firmware/protocol/firmware_link.hpp, which wraps this class for byte streams
// and is what the emulator and an in-process simulator use). After each step(), telemetry() holds
// the messages the Pico sends for that tick, stamped with host time.
//
// Behaviour (docs/protocol.md §3):
//  - nothing is streamed (telemetry().valid == false) and nothing moves before the first timesync;
//    each timesync sets the boot-clock -> host-time offset;
//  - more than timesync_timeout_s (+ timesync_grace_s, 15 ms, for the host's jitter) without a
//    timesync: motors to 0 at once, commands ignored until the next timesync (telemetry goes on);
//  - more than command_timeout_s without a command: stop;
//  - 214 selects body-velocity mode, 231 wheel-velocity mode, 230 raw PWM; 211 overwrites the
//    odometry pose, 222 the tick counters;
//  - an invalid calibration record: never drives (status().calibration_error says why);
//  - MBOT_VEL and MBOT_MOTOR_VEL carry the low-pass-filtered measured speeds the controller uses;
//    odometry integrates the raw per-tick encoder motion.
#include <mbot_lcm_msgs/mbot_analog_t.hpp>
#include <mbot_lcm_msgs/mbot_encoders_t.hpp>
#include <mbot_lcm_msgs/mbot_imu_t.hpp>
#include <mbot_lcm_msgs/mbot_motor_pwm_t.hpp>
#include <mbot_lcm_msgs/mbot_motor_vel_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/timestamp_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include <array>
#include <cstdint>

#include "firmware/control/calibration.hpp"
#include "firmware/control/geometry.hpp"
#include "firmware/control/kinematics.hpp"
#include "firmware/control/odometry.hpp"
#include "firmware/control/params.hpp"
#include "firmware/control/pid.hpp"
#include "firmware/control/wheel_controller.hpp"

namespace botlab::firmware {

/// The latest IMU sample (held between samples; the IMU runs at 200 Hz, the loop at 220 Hz).
struct ImuReading {
  std::array<float, 3> gyro{};   // rad/s, body frame (z up)
  std::array<float, 3> accel{};  // m/s^2
  bool valid = false;            // false until the IMU has produced a sample
  uint32_t sequence = 0;         // increments with every new sample
};

struct HardwareInputs {
  std::array<int64_t, kNumMotorSlots> encoder_counts{};  // raw counts, before encoder polarity
  ImuReading imu;
  float battery_volts = 11.1f;
};

struct HardwareOutputs {
  std::array<float, kNumMotorSlots> duty{};  // to the H-bridges, after motor polarity, in [-1, 1]
};

enum class DriveMode : uint8_t { kStopped = 0, kBodyVelocity, kWheelVelocity, kPwm };

/// The messages of one tick, as the Pico sends them (docs/protocol.md §3 topic table).
struct Telemetry {
  bool valid = false;  // false before the first timesync: nothing may be sent
  mbot_lcm_msgs::mbot_encoders_t encoders;   // 221
  mbot_lcm_msgs::pose2D_t odometry;          // 210
  mbot_lcm_msgs::mbot_imu_t imu;             // 220
  mbot_lcm_msgs::twist2D_t vel;              // 234
  mbot_lcm_msgs::mbot_motor_vel_t motor_vel;  // 232 (filtered measured wheel speeds, motor frame)
  mbot_lcm_msgs::mbot_motor_pwm_t motor_pwm;  // 233 (duty before motor polarity)
  mbot_lcm_msgs::mbot_analog_t analog;       // 223
};

struct FirmwareStatus {
  bool calibration_ok = false;
  char calibration_error[160] = {};  // empty when ok
  bool timesync_seen = false;
  bool timesync_lost = false;  // currently more than timesync_timeout_s since the last one
  DriveMode mode = DriveMode::kStopped;
  int64_t timesyncs = 0;
  int64_t commands_accepted = 0;
  int64_t commands_ignored = 0;  // arrived before the first timesync or while it was lost
  int64_t timesync_losses = 0;
  int64_t command_timeouts = 0;
  int64_t ticks = 0;
};

class Firmware {
 public:
  Firmware(const FirmwareParams& params, const Geometry& geometry, const CalibrationRecord& calibration);

  // ---- commands (call between ticks) ----
  void on_timesync(const mbot_lcm_msgs::timestamp_t& msg);
  void on_body_velocity_command(const mbot_lcm_msgs::twist2D_t& msg);        // 214
  void on_wheel_velocity_command(const mbot_lcm_msgs::mbot_motor_vel_t& msg);  // 231, motor frame
  void on_pwm_command(const mbot_lcm_msgs::mbot_motor_pwm_t& msg);           // 230
  void on_odometry_reset(const mbot_lcm_msgs::pose2D_t& msg);                // 211
  void on_encoders_reset(const mbot_lcm_msgs::mbot_encoders_t& msg);         // 222

  // ---- one control tick ----
  /// dt: the measured interval since the previous tick (s). Advances the boot clock by dt.
  HardwareOutputs step(const HardwareInputs& inputs, double dt);

  const Telemetry& telemetry() const { return telemetry_; }
  const FirmwareStatus& status() const { return status_; }
  int64_t boot_time_us() const { return clock_us_; }
  /// Host time for a boot-clock time (valid after the first timesync).
  int64_t host_time_us() const {
    return static_cast<int64_t>(static_cast<uint64_t>(clock_us_) + static_cast<uint64_t>(offset_us_));
  }
  const OdometryPose& odometry_pose() const { return odometry_.pose(); }
  const CalibrationRecord& calibration() const { return calibration_; }
  const Geometry& geometry() const { return geometry_; }
  const FirmwareParams& params() const { return params_; }

 private:
  bool commands_allowed();
  void note_command();
  void stop_now();
  void fill_telemetry(const HardwareInputs& inputs, double dt);

  FirmwareParams params_;
  Geometry geometry_;
  CalibrationRecord calibration_;
  FirmwareStatus status_;

  int64_t clock_us_ = 0;
  double clock_frac_us_ = 0.0;
  int64_t offset_us_ = 0;
  int64_t last_timesync_us_ = 0;
  int64_t last_command_us_ = 0;

  // set-points
  BodyTwist body_setpoint_;
  WheelSpeeds wheel_setpoint_;
  std::array<double, kNumMotorSlots> pwm_setpoint_{};

  // encoders
  bool have_counts_ = false;
  std::array<int64_t, kNumMotorSlots> last_counts_{};   // logical (after polarity)
  std::array<int64_t, kNumMotorSlots> tick_base_{};     // reported ticks = logical - base
  std::array<int32_t, kNumMotorSlots> delta_ticks_{};
  std::array<double, kNumMotorSlots> raw_speed_{};      // rad/s this tick

  WheelController left_, right_;
  Pid body_linear_, body_angular_;
  Odometry odometry_;
  double gyro_heading_ = 0.0;
  BodyTwist measured_body_;
  std::array<double, kNumMotorSlots> duty_{};  // logical duty (before motor polarity)

  Telemetry telemetry_;
};

const char* to_string(DriveMode mode);

}  // namespace botlab::firmware
