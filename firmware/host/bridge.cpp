#include "firmware/host/bridge.hpp"

#include <cmath>
#include <sstream>

#include "common/channels.hpp"
#include "common/lcm_codec.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/topics.hpp"

namespace botlab::firmware {

namespace m = mbot_lcm_msgs;
using namespace botlab::protocol;

BridgeCore::BridgeCore(LcmBus& bus, WriteFn write, const PlausibleLimits& limits)
    : bus_(bus), write_(std::move(write)), limits_(limits) {}

void BridgeCore::subscribe_commands() {
  const std::pair<const char*, uint16_t> commands[] = {
      {channels::kTimesync, kTopicTimesync},           {channels::kVelCmd, kTopicVelCmd},
      {channels::kMotorVelCmd, kTopicMotorVelCmd},     {channels::kMotorPwmCmd, kTopicMotorPwmCmd},
      {channels::kOdometryReset, kTopicOdometryReset}, {channels::kEncodersReset, kTopicEncodersReset},
  };
  for (const auto& [channel, topic] : commands) {
    const uint16_t t = topic;
    bus_.subscribe_raw(channel, [this, t](const void* data, int64_t size) { forward(t, data, size); });
  }
}

namespace {
template <class Msg>
bool lcm_to_frame(const void* data, int64_t size, uint16_t topic, uint8_t* out, std::size_t cap, std::size_t& n) {
  auto msg = decode_message<Msg>(data, size);
  if (!msg) return false;
  n = encode_message_frame(topic, *msg, out, cap);
  return n > 0;
}
}  // namespace

void BridgeCore::forward(uint16_t topic, const void* data, int64_t size) {
  uint8_t frame[kMaxFrameBytes];
  std::size_t n = 0;
  bool ok = false;
  switch (topic) {
    case kTopicTimesync: ok = lcm_to_frame<m::timestamp_t>(data, size, topic, frame, sizeof frame, n); break;
    case kTopicVelCmd: ok = lcm_to_frame<m::twist2D_t>(data, size, topic, frame, sizeof frame, n); break;
    case kTopicMotorVelCmd: ok = lcm_to_frame<m::mbot_motor_vel_t>(data, size, topic, frame, sizeof frame, n); break;
    case kTopicMotorPwmCmd: ok = lcm_to_frame<m::mbot_motor_pwm_t>(data, size, topic, frame, sizeof frame, n); break;
    case kTopicOdometryReset: ok = lcm_to_frame<m::pose2D_t>(data, size, topic, frame, sizeof frame, n); break;
    case kTopicEncodersReset: ok = lcm_to_frame<m::mbot_encoders_t>(data, size, topic, frame, sizeof frame, n); break;
    default: break;
  }
  if (!ok) {
    ++counters_.lcm_decode_failures;
    return;
  }
  if (!write_ || !write_(frame, n)) {
    ++counters_.write_failures;
    return;
  }
  ++counters_.frames_out;
  ++counters_.out_by_topic[topic];
}

void BridgeCore::publish_timesync(int64_t utime) {
  m::timestamp_t t;
  t.utime = utime;
  bus_.publish(channels::kTimesync, t);
}

void BridgeCore::on_device_reset() {
  // Bytes of a frame torn by the disconnect must not be glued to the next connection's stream.
  decoder_.clear();
}

void BridgeCore::on_serial_bytes(const uint8_t* data, std::size_t n) {
  decoder_.feed(data, n, [this](const Frame& f) { publish_frame(f); });
}

namespace {
// What the Pico sends is checked before it goes out: NaN, Inf or absurd values are dropped.
bool plausible(const m::pose2D_t& p, const PlausibleLimits& l) { return l.pose(p.x, p.y, p.theta); }
bool plausible(const m::twist2D_t& t, const PlausibleLimits& l) { return l.velocity(t.vx, t.vy, t.wz); }
bool plausible(const m::mbot_imu_t& imu, const PlausibleLimits&) {
  auto finite = [](const auto& a) {
    for (float v : a) {
      if (!std::isfinite(v)) return false;
    }
    return true;
  };
  return finite(imu.gyro) && finite(imu.accel) && finite(imu.mag) && finite(imu.angles_rpy) &&
         finite(imu.angles_quat) && std::isfinite(imu.temp);
}
bool plausible(const m::mbot_motor_vel_t& v, const PlausibleLimits&) {
  for (float x : v.velocity) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}
template <class Msg>
bool plausible(const Msg&, const PlausibleLimits&) {
  return true;
}

enum class Outcome { kPublished, kUnpackFailed, kImplausible };

template <class Msg>
Outcome publish_as(LcmBus& bus, const char* channel, const Frame& f, const PlausibleLimits& limits) {
  Msg msg{};
  if (!unpack(f.payload, f.length, msg)) return Outcome::kUnpackFailed;
  if (!plausible(msg, limits)) return Outcome::kImplausible;
  bus.publish(channel, msg);
  return Outcome::kPublished;
}
}  // namespace

void BridgeCore::publish_frame(const Frame& f) {
  Outcome r = Outcome::kUnpackFailed;
  const PlausibleLimits& l = limits_;
  switch (f.topic) {
    case kTopicOdometry: r = publish_as<m::pose2D_t>(bus_, channels::kOdometry, f, l); break;
    case kTopicImu: r = publish_as<m::mbot_imu_t>(bus_, channels::kImu, f, l); break;
    case kTopicEncoders: r = publish_as<m::mbot_encoders_t>(bus_, channels::kEncoders, f, l); break;
    case kTopicAnalogIn: r = publish_as<m::mbot_analog_t>(bus_, channels::kAnalogIn, f, l); break;
    case kTopicMotorVel: r = publish_as<m::mbot_motor_vel_t>(bus_, channels::kMotorVel, f, l); break;
    case kTopicMotorPwm: r = publish_as<m::mbot_motor_pwm_t>(bus_, channels::kMotorPwm, f, l); break;
    case kTopicVel: r = publish_as<m::twist2D_t>(bus_, channels::kVel, f, l); break;
    default: break;
  }
  if (r == Outcome::kImplausible) {
    ++counters_.implausible_in;
    return;
  }
  if (r != Outcome::kPublished) {
    ++counters_.wrong_direction_in;
    return;
  }
  ++counters_.frames_in;
  ++counters_.in_by_topic[f.topic];
}

std::string BridgeCore::counters_line() const {
  const DecoderStats& d = decoder_.stats();
  const BridgeCounters& c = counters_;
  std::ostringstream os;
  os << "frames_in=" << c.frames_in << " frames_out=" << c.frames_out << " bytes_in=" << d.bytes_in
     << " bytes_discarded=" << d.bytes_discarded << " bad_version=" << d.bad_version
     << " bad_header_checksum=" << d.bad_header_checksum << " bad_payload_checksum=" << d.bad_payload_checksum
     << " oversize_length=" << d.oversize_length << " unknown_topic=" << d.unknown_topic
     << " bad_length=" << d.bad_length << " wrong_direction_in=" << c.wrong_direction_in
     << " lcm_decode_failures=" << c.lcm_decode_failures << " write_failures=" << c.write_failures
     << " dropped_no_device=" << c.dropped_no_device << " opens=" << c.opens << " open_failures=" << c.open_failures
     << " read_errors=" << c.read_errors << " implausible_in=" << c.implausible_in;
  for (const auto& [t, n] : c.in_by_topic) os << " in_" << t << "=" << n;
  for (const auto& [t, n] : c.out_by_topic) os << " out_" << t << "=" << n;
  return os.str();
}

}  // namespace botlab::firmware
