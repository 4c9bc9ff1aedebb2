#pragma once
// The Pico <-> host serial frame (docs/protocol.md §3), portable (no heap, fixed buffers):
//   0xFF | 0xFE | len lo | len hi | cksum(len) | topic lo | topic hi | payload[len] | cksum(topic, payload)
// checksum = 255 - (sum of the covered bytes mod 256).
//
// FrameDecoder is incremental: feed it bytes as they arrive, in any chunking. It resynchronises
// after garbage (a frame that fails a check is dropped one byte at a time and the following bytes
// are scanned again, so a valid frame hidden behind a false start is still found), checks the
// version, both checksums and the payload length against the topic table, and counts every
// dropped byte and frame by reason. The topic and its length are checked as soon as the 7 header
// bytes are in, so a false header announcing a long payload never holds back the good frames
// behind it. It never reads past its buffer whatever the input.
#include <cstddef>
#include <cstdint>

namespace botlab::protocol {

inline constexpr uint8_t kSyncByte = 0xFF;
inline constexpr uint8_t kVersionByte = 0xFE;
inline constexpr std::size_t kHeaderBytes = 7;   // sync .. topic hi
inline constexpr std::size_t kOverheadBytes = 8;  // header + trailing checksum
/// Longest payload the decoder buffers; longer announced lengths are treated as garbage.
inline constexpr std::size_t kMaxPayloadBytes = 1024;
inline constexpr std::size_t kMaxFrameBytes = kOverheadBytes + kMaxPayloadBytes;

/// 255 - (sum mod 256) over [data, data + n).
uint8_t checksum(const uint8_t* data, std::size_t n, uint32_t initial_sum = 0);

/// Writes a frame into out; returns its size, or 0 if it does not fit in `capacity` or the
/// payload is longer than 65535 bytes.
std::size_t encode_frame(uint16_t topic, const uint8_t* payload, std::size_t payload_size, uint8_t* out,
                         std::size_t capacity);

struct Frame {
  uint16_t topic = 0;
  uint16_t length = 0;
  const uint8_t* payload = nullptr;  // valid until the decoder is fed again
};

struct DecoderStats {
  uint64_t bytes_in = 0;
  uint64_t frames_ok = 0;
  uint64_t bytes_discarded = 0;       // bytes not part of any accepted or counted frame (garbage)
  uint64_t bad_version = 0;           // 0xFF not followed by 0xFE
  uint64_t bad_header_checksum = 0;
  uint64_t bad_payload_checksum = 0;
  uint64_t oversize_length = 0;       // announced length > kMaxPayloadBytes
  uint64_t unknown_topic = 0;         // valid header checksum, topic not in the table (header dropped)
  uint64_t bad_length = 0;            // valid header checksum, length wrong for the topic (header dropped)
  uint64_t bytes_in_dropped_frames = 0;  // (0: such headers are garbage, their bytes are in bytes_discarded)
  uint64_t frames_dropped() const { return unknown_topic + bad_length; }
  uint64_t errors() const {
    return bad_version + bad_header_checksum + bad_payload_checksum + oversize_length + unknown_topic + bad_length;
  }
};

class FrameDecoder {
 public:
  /// Checks each topic's payload length; the default accepts the docs/protocol.md topic table.
  /// expected_length(topic) returns the payload size, or -1 for an unknown topic.
  using LengthFn = int (*)(uint16_t topic);
  explicit FrameDecoder(LengthFn expected_length = nullptr);

  /// Feeds bytes; calls on_frame(const Frame&) for every valid frame, in order.
  template <class OnFrame>
  void feed(const uint8_t* data, std::size_t n, OnFrame&& on_frame) {
    for (std::size_t i = 0; i < n; ++i) {
      push(data[i]);
      Frame f;
      while (poll(f)) on_frame(f);
    }
  }

  /// Lower-level interface: push one byte, then poll() until it returns false.
  void push(uint8_t byte);
  bool poll(Frame& out);

  const DecoderStats& stats() const { return stats_; }
  void reset_stats() { stats_ = {}; }
  /// Forgets buffered bytes (counted as discarded), e.g. when the line was reconnected.
  void clear() {
    stats_.bytes_discarded += len_ - consume_;
    len_ = 0;
    consume_ = 0;
  }
  /// Bytes waiting for the rest of a frame.
  std::size_t buffered() const { return len_; }

 private:
  void drop(std::size_t n, bool garbage);

  LengthFn expected_length_;
  uint8_t buf_[kMaxFrameBytes];
  std::size_t len_ = 0;
  std::size_t consume_ = 0;  // bytes of the frame returned by the last poll(), dropped on the next call
  DecoderStats stats_;
};

}  // namespace botlab::protocol
