#pragma once
// The Pico <-> host topic table (docs/protocol.md §3).
#include <cstddef>
#include <cstdint>

namespace botlab::protocol {

enum class Direction : uint8_t { kHostToPico, kPicoToHost };

enum Topic : uint16_t {
  kTopicTimesync = 201,
  kTopicOdometry = 210,
  kTopicOdometryReset = 211,
  kTopicVelCmd = 214,
  kTopicImu = 220,
  kTopicEncoders = 221,
  kTopicEncodersReset = 222,
  kTopicAnalogIn = 223,
  kTopicMotorPwmCmd = 230,
  kTopicMotorVelCmd = 231,
  kTopicMotorVel = 232,
  kTopicMotorPwm = 233,
  kTopicVel = 234,
};

struct TopicInfo {
  uint16_t id;
  const char* channel;  // the LCM channel (same spelling as botlab::channels)
  uint16_t payload_bytes;
  Direction direction;
};

inline constexpr TopicInfo kTopics[] = {
    {kTopicTimesync, "MBOT_TIMESYNC", 8, Direction::kHostToPico},
    {kTopicOdometry, "MBOT_ODOMETRY", 20, Direction::kPicoToHost},
    {kTopicOdometryReset, "MBOT_ODOMETRY_RESET", 20, Direction::kHostToPico},
    {kTopicVelCmd, "MBOT_VEL_CMD", 20, Direction::kHostToPico},
    {kTopicImu, "MBOT_IMU", 76, Direction::kPicoToHost},
    {kTopicEncoders, "MBOT_ENCODERS", 48, Direction::kPicoToHost},
    {kTopicEncodersReset, "MBOT_ENCODERS_RESET", 48, Direction::kHostToPico},
    {kTopicAnalogIn, "MBOT_ANALOG_IN", 32, Direction::kPicoToHost},
    {kTopicMotorPwmCmd, "MBOT_MOTOR_PWM_CMD", 20, Direction::kHostToPico},
    {kTopicMotorVelCmd, "MBOT_MOTOR_VEL_CMD", 20, Direction::kHostToPico},
    {kTopicMotorVel, "MBOT_MOTOR_VEL", 20, Direction::kPicoToHost},
    {kTopicMotorPwm, "MBOT_MOTOR_PWM", 20, Direction::kPicoToHost},
    {kTopicVel, "MBOT_VEL", 20, Direction::kPicoToHost},
};

/// The table entry for a topic id, or nullptr.
inline const TopicInfo* find_topic(uint16_t id) {
  for (const auto& t : kTopics)
    if (t.id == id) return &t;
  return nullptr;
}

/// Payload size for a topic, -1 if unknown (FrameDecoder's default length check).
inline int topic_payload_size(uint16_t id) {
  const TopicInfo* t = find_topic(id);
  return t != nullptr ? t->payload_bytes : -1;
}

}  // namespace botlab::protocol
