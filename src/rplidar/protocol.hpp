#pragma once
// SLAMTEC RPLidar A1 serial protocol (docs/protocol.md), I/O-free: request and response encoding
// for both ends of the line (the driver and the simulator's emulated lidar).
//
// Host -> lidar: A5 <cmd> (commands >= 0x80 add <size> <payload> <checksum = XOR of all bytes>).
// Lidar -> host: a response descriptor A5 5A <len: 30 bits LE> <mode: 2 bits> <type>, then one
// response of len bytes (mode 0) or a stream of them (mode 1, the scan).
// A standard scan node is 5 bytes:
//   byte 0: bit 0 start (first node of a new revolution), bit 1 = !start, bits 2-7 quality
//   byte 1: bit 0 check bit (always 1), bits 1-7 angle_q6 bits 0-6
//   byte 2: angle_q6 bits 7-14            (angle in degrees = angle_q6 / 64, clockwise)
//   bytes 3-4: distance_q2, little-endian (distance in mm = distance_q2 / 4; 0 = no return)
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace botlab::rplidar {

inline constexpr uint8_t kRequestSync = 0xA5;
inline constexpr uint8_t kResponseSync1 = 0xA5;
inline constexpr uint8_t kResponseSync2 = 0x5A;
inline constexpr std::size_t kDescriptorBytes = 7;
inline constexpr std::size_t kNodeBytes = 5;
inline constexpr std::size_t kInfoBytes = 20;
inline constexpr std::size_t kHealthBytes = 3;
inline constexpr int kBaudRate = 115200;  // A1, 8N1

enum class Command : uint8_t {
  kStop = 0x25,
  kReset = 0x40,
  kScan = 0x20,
  kForceScan = 0x21,
  kGetInfo = 0x50,
  kGetHealth = 0x52,
};

/// Response data types (the descriptor's last byte).
enum class ResponseType : uint8_t {
  kScan = 0x81,
  kInfo = 0x04,
  kHealth = 0x06,
};

enum class SendMode : uint8_t { kSingle = 0, kMultiple = 1 };

struct Descriptor {
  uint32_t length = 0;  // 30 bits
  SendMode mode = SendMode::kSingle;
  uint8_t type = 0;
  bool operator==(const Descriptor&) const = default;
};

struct DeviceInfo {
  uint8_t model = 0;
  uint8_t firmware_minor = 0;
  uint8_t firmware_major = 0;
  uint8_t hardware = 0;
  std::array<uint8_t, 16> serial{};
  bool operator==(const DeviceInfo&) const = default;
};
std::string serial_hex(const DeviceInfo& info);

enum class HealthStatus : uint8_t { kGood = 0, kWarning = 1, kError = 2 };
struct Health {
  HealthStatus status = HealthStatus::kGood;
  uint16_t error_code = 0;
  bool operator==(const Health&) const = default;
};
const char* to_string(HealthStatus status);

/// One measurement exactly as on the wire.
struct RawNode {
  bool start = false;
  uint8_t quality = 0;       // 6 bits
  uint16_t angle_q6 = 0;     // 15 bits, clockwise degrees * 64
  uint16_t distance_q2 = 0;  // mm * 4
  bool operator==(const RawNode&) const = default;
  double angle_deg() const { return angle_q6 / 64.0; }
  double distance_m() const { return distance_q2 / 4000.0; }
};

/// Largest valid angle_q6: 360 degrees.
inline constexpr uint16_t kMaxAngleQ6 = 360 * 64;

// Host -> lidar.
std::array<uint8_t, 2> encode_request(Command command);

// Lidar -> host.
std::array<uint8_t, kDescriptorBytes> encode_descriptor(const Descriptor& d);
std::optional<Descriptor> decode_descriptor(const uint8_t* bytes);  // kDescriptorBytes; nullopt = no sync
std::array<uint8_t, kNodeBytes> encode_node(const RawNode& node);
/// nullopt when the check bits fail (start == !start, check bit 0) or the angle exceeds 360°.
std::optional<RawNode> decode_node(const uint8_t* bytes);
std::array<uint8_t, kInfoBytes> encode_info(const DeviceInfo& info);
DeviceInfo decode_info(const uint8_t* bytes);
std::array<uint8_t, kHealthBytes> encode_health(const Health& health);
Health decode_health(const uint8_t* bytes);

/// The descriptors the A1 sends for each request.
Descriptor scan_descriptor();
Descriptor info_descriptor();
Descriptor health_descriptor();

/// Angle conversion: the A1 reports clockwise degrees; botlab (and the MBot's LIDAR) uses
/// counter-clockwise radians in [0, 2π): theta = (2π - angle) mod 2π, plus a mounting offset.
double ccw_theta(uint16_t angle_q6, double offset_rad = 0.0);
/// Inverse, for the emulator: the clockwise angle_q6 of a counter-clockwise theta.
uint16_t angle_q6_from_ccw(double theta_rad);

}  // namespace botlab::rplidar
