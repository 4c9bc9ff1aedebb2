#include "firmware/protocol/firmware_link.hpp"

#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/topics.hpp"

namespace botlab::protocol {

void FirmwareLink::receive(const uint8_t* data, std::size_t n) {
  decoder_.feed(data, n, [this](const Frame& f) { dispatch(f.topic, f.payload, f.length); });
}

void FirmwareLink::dispatch(uint16_t topic, const uint8_t* payload, std::size_t length) {
  namespace m = mbot_lcm_msgs;
  bool ok = false;
  switch (topic) {
    case kTopicTimesync: {
      m::timestamp_t msg;
      if ((ok = unpack(payload, length, msg))) firmware_.on_timesync(msg);
      break;
    }
    case kTopicVelCmd: {
      m::twist2D_t msg;
      if ((ok = unpack(payload, length, msg))) firmware_.on_body_velocity_command(msg);
      break;
    }
    case kTopicMotorVelCmd: {
      m::mbot_motor_vel_t msg;
      if ((ok = unpack(payload, length, msg))) firmware_.on_wheel_velocity_command(msg);
      break;
    }
    case kTopicMotorPwmCmd: {
      m::mbot_motor_pwm_t msg;
      if ((ok = unpack(payload, length, msg))) firmware_.on_pwm_command(msg);
      break;
    }
    case kTopicOdometryReset: {
      m::pose2D_t msg;
      if ((ok = unpack(payload, length, msg))) firmware_.on_odometry_reset(msg);
      break;
    }
    case kTopicEncodersReset: {
      m::mbot_encoders_t msg;
      if ((ok = unpack(payload, length, msg))) firmware_.on_encoders_reset(msg);
      break;
    }
    default: break;
  }
  if (ok)
    ++stats_.commands_dispatched;
  else
    ++stats_.wrong_direction;
}

std::size_t FirmwareLink::encode_telemetry(uint8_t* out, std::size_t capacity) {
  const firmware::Telemetry& t = firmware_.telemetry();
  if (!t.valid || capacity < kMaxTelemetryBytes) return 0;
  std::size_t n = 0;
  n += encode_message_frame(kTopicEncoders, t.encoders, out + n, capacity - n);
  n += encode_message_frame(kTopicOdometry, t.odometry, out + n, capacity - n);
  n += encode_message_frame(kTopicImu, t.imu, out + n, capacity - n);
  n += encode_message_frame(kTopicVel, t.vel, out + n, capacity - n);
  n += encode_message_frame(kTopicMotorVel, t.motor_vel, out + n, capacity - n);
  n += encode_message_frame(kTopicAnalogIn, t.analog, out + n, capacity - n);
  n += encode_message_frame(kTopicMotorPwm, t.motor_pwm, out + n, capacity - n);
  stats_.telemetry_frames += 7;
  return n;
}

}  // namespace botlab::protocol
