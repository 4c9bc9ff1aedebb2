#pragma once
// The host side of the serial link (what mbot_lcm_serial runs), without the device I/O: bytes
// from the Pico are decoded and each topic is published on its LCM channel; LCM messages on the
// command channels (and MBOT_TIMESYNC) are packed into frames for the Pico. Everything dropped is
// counted by reason.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "common/lcm_bus.hpp"
#include "common/plausibility.hpp"
#include "firmware/protocol/frame.hpp"

namespace botlab::firmware {

struct BridgeCounters {
  uint64_t frames_in = 0;          // valid frames from the Pico, published
  uint64_t frames_out = 0;         // frames written to the Pico
  uint64_t wrong_direction_in = 0;  // host -> Pico topics arriving from the Pico (dropped)
  uint64_t lcm_decode_failures = 0;  // malformed LCM messages on a command channel (dropped)
  uint64_t write_failures = 0;     // frames that could not be written (device gone or full)
  uint64_t dropped_no_device = 0;  // commands while the device was closed
  uint64_t opens = 0;
  uint64_t open_failures = 0;
  uint64_t read_errors = 0;
  uint64_t implausible_in = 0;     // non-finite or implausible odometry / velocities / IMU from the Pico (dropped)
  std::map<uint16_t, uint64_t> in_by_topic;
  std::map<uint16_t, uint64_t> out_by_topic;
};

class BridgeCore {
 public:
  /// write(bytes, n) sends to the device; returns false if it could not (device closed/error).
  using WriteFn = std::function<bool(const uint8_t*, std::size_t)>;
  BridgeCore(LcmBus& bus, WriteFn write, const PlausibleLimits& limits = {});

  /// Subscribes to the host -> Pico channels (MBOT_TIMESYNC, MBOT_VEL_CMD, MBOT_MOTOR_VEL_CMD,
  /// MBOT_MOTOR_PWM_CMD, MBOT_ODOMETRY_RESET, MBOT_ENCODERS_RESET).
  void subscribe_commands();
  /// Bytes read from the device.
  void on_serial_bytes(const uint8_t* data, std::size_t n);
  /// An LCM message (LCM-encoded) for a host -> Pico topic; packs and writes it.
  void forward(uint16_t topic, const void* lcm_data, int64_t size);
  /// Publishes a timestamp_t with the current wall time on MBOT_TIMESYNC.
  void publish_timesync(int64_t utime);
  /// A new device connection: the decoder starts clean (stats kept).
  void on_device_reset();

  BridgeCounters& counters() { return counters_; }
  const protocol::DecoderStats& decoder_stats() const { return decoder_.stats(); }
  /// "frames_in=... frames_out=... bytes_in=... bytes_discarded=... bad_version=... ..." on one line.
  std::string counters_line() const;

 private:
  void publish_frame(const protocol::Frame& f);

  LcmBus& bus_;
  WriteFn write_;
  PlausibleLimits limits_;
  protocol::FrameDecoder decoder_;
  BridgeCounters counters_;
};

}  // namespace botlab::firmware
