#include "firmware/protocol/frame.hpp"

#include <cstring>

#include "firmware/protocol/topics.hpp"

namespace botlab::protocol {

uint8_t checksum(const uint8_t* data, std::size_t n, uint32_t initial_sum) {
  uint32_t sum = initial_sum;
  for (std::size_t i = 0; i < n; ++i) sum += data[i];
  return static_cast<uint8_t>(255u - (sum % 256u));
}

std::size_t encode_frame(uint16_t topic, const uint8_t* payload, std::size_t payload_size, uint8_t* out,
                         std::size_t capacity) {
  if (payload_size > 0xFFFF || out == nullptr || capacity < payload_size + kOverheadBytes) return 0;
  if (payload_size > 0 && payload == nullptr) return 0;
  out[0] = kSyncByte;
  out[1] = kVersionByte;
  out[2] = static_cast<uint8_t>(payload_size & 0xFF);
  out[3] = static_cast<uint8_t>(payload_size >> 8);
  out[4] = checksum(out + 2, 2);
  out[5] = static_cast<uint8_t>(topic & 0xFF);
  out[6] = static_cast<uint8_t>(topic >> 8);
  if (payload_size > 0) std::memcpy(out + 7, payload, payload_size);
  out[7 + payload_size] = checksum(out + 5, 2 + payload_size);
  return payload_size + kOverheadBytes;
}

FrameDecoder::FrameDecoder(LengthFn expected_length)
    : expected_length_(expected_length != nullptr ? expected_length : &topic_payload_size) {}

void FrameDecoder::drop(std::size_t n, bool garbage) {
  if (n > len_) n = len_;
  if (garbage) stats_.bytes_discarded += n;
  std::memmove(buf_, buf_ + n, len_ - n);
  len_ -= n;
}

void FrameDecoder::push(uint8_t byte) {
  if (consume_ > 0) {
    drop(consume_, false);
    consume_ = 0;
  }
  ++stats_.bytes_in;
  if (len_ == 0 && byte != kSyncByte) {
    ++stats_.bytes_discarded;  // fast path for garbage between frames
    return;
  }
  if (len_ >= kMaxFrameBytes) drop(1, true);  // cannot happen: poll() resolves every full frame
  buf_[len_++] = byte;
}

bool FrameDecoder::poll(Frame& out) {
  if (consume_ > 0) {
    drop(consume_, false);
    consume_ = 0;
  }
  for (;;) {
    if (len_ == 0) return false;
    if (buf_[0] != kSyncByte) {
      std::size_t skip = 1;
      while (skip < len_ && buf_[skip] != kSyncByte) ++skip;
      drop(skip, true);
      continue;
    }
    if (len_ < 2) return false;
    if (buf_[1] != kVersionByte) {
      ++stats_.bad_version;
      drop(1, true);
      continue;
    }
    if (len_ < 5) return false;
    if (checksum(buf_ + 2, 2) != buf_[4]) {
      ++stats_.bad_header_checksum;
      drop(1, true);
      continue;
    }
    const std::size_t n = static_cast<std::size_t>(buf_[2]) | (static_cast<std::size_t>(buf_[3]) << 8);
    if (n > kMaxPayloadBytes) {
      ++stats_.oversize_length;
      drop(1, true);
      continue;
    }
    // The topic follows the header: an unknown topic or a length other than the topic's proves
    // the header false right here, without waiting for (up to 1 KB of) payload that is in fact
    // the next good frames. Resynchronise at the next byte, as for any bad header.
    if (len_ < kHeaderBytes) return false;
    const uint16_t topic = static_cast<uint16_t>(buf_[5] | (buf_[6] << 8));
    const int expected = expected_length_(topic);
    if (expected < 0) {
      ++stats_.unknown_topic;
      drop(1, true);
      continue;
    }
    if (static_cast<std::size_t>(expected) != n) {
      ++stats_.bad_length;
      drop(1, true);
      continue;
    }
    if (len_ < n + kOverheadBytes) return false;
    if (checksum(buf_ + 5, 2 + n) != buf_[7 + n]) {
      ++stats_.bad_payload_checksum;
      drop(1, true);
      continue;
    }
    ++stats_.frames_ok;
    out.topic = topic;
    out.length = static_cast<uint16_t>(n);
    out.payload = buf_ + 7;
    consume_ = n + kOverheadBytes;
    return true;
  }
}

}  // namespace botlab::protocol
