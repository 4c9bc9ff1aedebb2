// libFuzzer target for the serial frame decoder and payload unpacking (optional; clang only):
//   cmake --build build --target firmware_frame_decoder_fuzzer && build/bin/firmware_frame_decoder_fuzzer -max_total_time=60
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/frame.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/topics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace botlab::protocol;
  FrameDecoder decoder;
  uint64_t delivered = 0;
  // First byte picks a chunk size so that chunk boundaries are explored too.
  const std::size_t chunk = size > 0 ? 1 + data[0] % 64 : 1;
  for (std::size_t pos = 0; pos < size; pos += chunk) {
    const std::size_t n = pos + chunk <= size ? chunk : size - pos;
    decoder.feed(data + pos, n, [&](const Frame& f) {
      delivered += f.length + kOverheadBytes;
      if (topic_payload_size(f.topic) != static_cast<int>(f.length)) __builtin_trap();
      mbot_lcm_msgs::mbot_imu_t imu;
      mbot_lcm_msgs::twist2D_t tw;
      mbot_lcm_msgs::mbot_encoders_t enc;
      (void)unpack(f.payload, f.length, imu);
      (void)unpack(f.payload, f.length, tw);
      (void)unpack(f.payload, f.length, enc);
    });
  }
  const DecoderStats& s = decoder.stats();
  if (s.bytes_in != delivered + s.bytes_discarded + s.bytes_in_dropped_frames + decoder.buffered()) __builtin_trap();
  return 0;
}
