#pragma once
// Payload packing of each topic's message: the mbot_lcm_msgs fields in declaration order,
// little-endian, no padding (docs/protocol.md §3) -- not the LCM encoding.
//   pack(msg, out)            writes PayloadSize<Msg> bytes
//   unpack(data, size, msg)   false (msg untouched) unless size == PayloadSize<Msg>
//   encode_message_frame(...) a whole frame for a topic
#include <mbot_lcm_msgs/mbot_analog_t.hpp>
#include <mbot_lcm_msgs/mbot_encoders_t.hpp>
#include <mbot_lcm_msgs/mbot_imu_t.hpp>
#include <mbot_lcm_msgs/mbot_motor_pwm_t.hpp>
#include <mbot_lcm_msgs/mbot_motor_vel_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/timestamp_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include <cstddef>
#include <cstdint>

#include "firmware/protocol/frame.hpp"

namespace botlab::protocol {

template <class Msg>
struct PayloadSize;
template <> struct PayloadSize<mbot_lcm_msgs::timestamp_t> { static constexpr std::size_t value = 8; };
template <> struct PayloadSize<mbot_lcm_msgs::pose2D_t> { static constexpr std::size_t value = 20; };
template <> struct PayloadSize<mbot_lcm_msgs::twist2D_t> { static constexpr std::size_t value = 20; };
template <> struct PayloadSize<mbot_lcm_msgs::mbot_imu_t> { static constexpr std::size_t value = 76; };
template <> struct PayloadSize<mbot_lcm_msgs::mbot_encoders_t> { static constexpr std::size_t value = 48; };
template <> struct PayloadSize<mbot_lcm_msgs::mbot_analog_t> { static constexpr std::size_t value = 32; };
template <> struct PayloadSize<mbot_lcm_msgs::mbot_motor_pwm_t> { static constexpr std::size_t value = 20; };
template <> struct PayloadSize<mbot_lcm_msgs::mbot_motor_vel_t> { static constexpr std::size_t value = 20; };
template <class Msg>
inline constexpr std::size_t kPayloadSize = PayloadSize<Msg>::value;

void pack(const mbot_lcm_msgs::timestamp_t& m, uint8_t* out);
void pack(const mbot_lcm_msgs::pose2D_t& m, uint8_t* out);
void pack(const mbot_lcm_msgs::twist2D_t& m, uint8_t* out);
void pack(const mbot_lcm_msgs::mbot_imu_t& m, uint8_t* out);
void pack(const mbot_lcm_msgs::mbot_encoders_t& m, uint8_t* out);
void pack(const mbot_lcm_msgs::mbot_analog_t& m, uint8_t* out);
void pack(const mbot_lcm_msgs::mbot_motor_pwm_t& m, uint8_t* out);
void pack(const mbot_lcm_msgs::mbot_motor_vel_t& m, uint8_t* out);

bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::timestamp_t& m);
bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::pose2D_t& m);
bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::twist2D_t& m);
bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::mbot_imu_t& m);
bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::mbot_encoders_t& m);
bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::mbot_analog_t& m);
bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::mbot_motor_pwm_t& m);
bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::mbot_motor_vel_t& m);

/// A frame carrying msg on `topic`; returns its size (0 if it does not fit).
template <class Msg>
std::size_t encode_message_frame(uint16_t topic, const Msg& msg, uint8_t* out, std::size_t capacity) {
  uint8_t payload[kPayloadSize<Msg>];
  pack(msg, payload);
  return encode_frame(topic, payload, sizeof payload, out, capacity);
}

}  // namespace botlab::protocol
