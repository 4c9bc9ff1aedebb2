#include "rplidar/protocol.hpp"

#include <cmath>
#include <numbers>

namespace botlab::rplidar {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

std::string serial_hex(const DeviceInfo& info) {
  static const char* kHex = "0123456789ABCDEF";
  std::string out;
  for (uint8_t b : info.serial) {
    out.push_back(kHex[b >> 4]);
    out.push_back(kHex[b & 0xF]);
  }
  return out;
}

const char* to_string(HealthStatus status) {
  switch (status) {
    case HealthStatus::kGood: return "good";
    case HealthStatus::kWarning: return "warning";
    case HealthStatus::kError: return "error";
  }
  return "unknown";
}

std::array<uint8_t, 2> encode_request(Command command) { return {kRequestSync, static_cast<uint8_t>(command)}; }

std::array<uint8_t, kDescriptorBytes> encode_descriptor(const Descriptor& d) {
  const uint32_t word = (d.length & 0x3FFFFFFFu) | (static_cast<uint32_t>(d.mode) << 30);
  return {kResponseSync1,
          kResponseSync2,
          static_cast<uint8_t>(word & 0xFF),
          static_cast<uint8_t>((word >> 8) & 0xFF),
          static_cast<uint8_t>((word >> 16) & 0xFF),
          static_cast<uint8_t>((word >> 24) & 0xFF),
          d.type};
}

std::optional<Descriptor> decode_descriptor(const uint8_t* b) {
  if (b[0] != kResponseSync1 || b[1] != kResponseSync2) return std::nullopt;
  const uint32_t word = static_cast<uint32_t>(b[2]) | (static_cast<uint32_t>(b[3]) << 8) |
                        (static_cast<uint32_t>(b[4]) << 16) | (static_cast<uint32_t>(b[5]) << 24);
  Descriptor d;
  d.length = word & 0x3FFFFFFFu;
  d.mode = static_cast<SendMode>(word >> 30);
  d.type = b[6];
  return d;
}

std::array<uint8_t, kNodeBytes> encode_node(const RawNode& n) {
  const uint8_t s = n.start ? 1 : 0;
  const uint16_t a = n.angle_q6 & 0x7FFF;
  return {static_cast<uint8_t>((n.quality << 2) | (s ^ 1) << 1 | s), static_cast<uint8_t>(((a & 0x7F) << 1) | 1),
          static_cast<uint8_t>(a >> 7), static_cast<uint8_t>(n.distance_q2 & 0xFF),
          static_cast<uint8_t>(n.distance_q2 >> 8)};
}

std::optional<RawNode> decode_node(const uint8_t* b) {
  const bool start = (b[0] & 1) != 0;
  const bool inverse = (b[0] & 2) != 0;
  if (start == inverse || (b[1] & 1) == 0) return std::nullopt;
  RawNode n;
  n.start = start;
  n.quality = static_cast<uint8_t>(b[0] >> 2);
  n.angle_q6 = static_cast<uint16_t>((b[1] >> 1) | (static_cast<uint16_t>(b[2]) << 7));
  n.distance_q2 = static_cast<uint16_t>(b[3] | (static_cast<uint16_t>(b[4]) << 8));
  if (n.angle_q6 > kMaxAngleQ6) return std::nullopt;
  return n;
}

std::array<uint8_t, kInfoBytes> encode_info(const DeviceInfo& info) {
  std::array<uint8_t, kInfoBytes> out{info.model, info.firmware_minor, info.firmware_major, info.hardware};
  for (std::size_t i = 0; i < info.serial.size(); ++i) out[4 + i] = info.serial[i];
  return out;
}

DeviceInfo decode_info(const uint8_t* b) {
  DeviceInfo info{b[0], b[1], b[2], b[3], {}};
  for (std::size_t i = 0; i < info.serial.size(); ++i) info.serial[i] = b[4 + i];
  return info;
}

std::array<uint8_t, kHealthBytes> encode_health(const Health& h) {
  return {static_cast<uint8_t>(h.status), static_cast<uint8_t>(h.error_code & 0xFF),
          static_cast<uint8_t>(h.error_code >> 8)};
}

Health decode_health(const uint8_t* b) {
  Health h;
  h.status = b[0] <= 2 ? static_cast<HealthStatus>(b[0]) : HealthStatus::kError;
  h.error_code = static_cast<uint16_t>(b[1] | (b[2] << 8));
  return h;
}

Descriptor scan_descriptor() { return {kNodeBytes, SendMode::kMultiple, static_cast<uint8_t>(ResponseType::kScan)}; }
Descriptor info_descriptor() { return {kInfoBytes, SendMode::kSingle, static_cast<uint8_t>(ResponseType::kInfo)}; }
Descriptor health_descriptor() {
  return {kHealthBytes, SendMode::kSingle, static_cast<uint8_t>(ResponseType::kHealth)};
}

double ccw_theta(uint16_t angle_q6, double offset_rad) {
  double theta = kTwoPi - angle_q6 / 64.0 * (std::numbers::pi / 180.0) + offset_rad;
  theta = std::fmod(theta, kTwoPi);
  if (theta < 0.0) theta += kTwoPi;
  if (theta >= kTwoPi) theta = 0.0;
  return theta;
}

uint16_t angle_q6_from_ccw(double theta_rad) {
  double cw = std::fmod(kTwoPi - theta_rad, kTwoPi);
  if (cw < 0.0) cw += kTwoPi;
  long q = std::lround(cw * (180.0 / std::numbers::pi) * 64.0);
  if (q >= kMaxAngleQ6) q -= kMaxAngleQ6;
  return static_cast<uint16_t>(q);
}

}  // namespace botlab::rplidar
