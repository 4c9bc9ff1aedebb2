#pragma once
// The firmware on the byte stream, exactly as the Pico is on /dev/mbot_lcm: received bytes are
// decoded and dispatched to Firmware's on_*() commands; after each Firmware::step() the tick's
// telemetry is encoded as frames (encoders, odometry, IMU, body velocity, wheel velocities,
// analog, PWM -- nothing before the first timesync). No heap; usable in-process (the simulator)
// and behind a pseudo-terminal (mbot_firmware_emu).
#include <cstddef>
#include <cstdint>

#include "firmware/control/firmware.hpp"
#include "firmware/protocol/frame.hpp"

namespace botlab::protocol {

struct LinkStats {
  uint64_t commands_dispatched = 0;
  uint64_t wrong_direction = 0;  // Pico -> host topics received by the Pico (dropped)
  uint64_t telemetry_frames = 0;
};

class FirmwareLink {
 public:
  /// Largest telemetry burst of one tick.
  static constexpr std::size_t kMaxTelemetryBytes = 7 * kOverheadBytes + 48 + 20 + 76 + 20 + 20 + 32 + 20;

  explicit FirmwareLink(firmware::Firmware& firmware) : firmware_(firmware) {}

  /// Bytes from the host, any chunking.
  void receive(const uint8_t* data, std::size_t n);
  /// One decoded frame from the host (topic and payload), for callers that decode themselves.
  void dispatch(uint16_t topic, const uint8_t* payload, std::size_t length);

  /// Encodes the last tick's telemetry into out; returns the bytes written (0 before the first
  /// timesync, or if capacity < kMaxTelemetryBytes).
  std::size_t encode_telemetry(uint8_t* out, std::size_t capacity);

  const DecoderStats& decoder_stats() const { return decoder_.stats(); }
  const LinkStats& stats() const { return stats_; }

 private:
  firmware::Firmware& firmware_;
  FrameDecoder decoder_;
  LinkStats stats_;
};

}  // namespace botlab::protocol
