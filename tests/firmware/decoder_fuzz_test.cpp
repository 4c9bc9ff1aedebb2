// Seeded random-bytes fuzzing of the frame decoder in the normal test suite: over a million
// frames (valid, corrupted, truncated, unknown topics, wrong lengths, pure noise) in bounded time.
// Checks: no crash; every byte accounted for; every delivered frame is well-formed; the intact
// frames come through in order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "firmware/plant/rng.hpp"
#include "firmware/protocol/frame.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/topics.hpp"

using namespace botlab::protocol;

TEST(DecoderFuzz, MillionRandomFramesNoCrashEveryByteAccountedFor) {
  botlab::plant::Rng rng(20261213);
  FrameDecoder decoder;
  constexpr int kFrames = 1'000'000;
  int64_t next_seq = 0;       // sequence numbers of intact frames, in order
  int64_t intact_sent = 0;
  int64_t delivered_intact = 0, phantom = 0, out_of_order = 0;
  int64_t last_seq = -1;
  uint64_t delivered_bytes = 0;
  std::vector<uint8_t> chunk;
  chunk.reserve(1 << 16);
  uint8_t frame[kMaxFrameBytes];
  uint8_t payload[kMaxPayloadBytes];
  auto on_frame = [&](const Frame& f) {
    delivered_bytes += f.length + kOverheadBytes;
    ASSERT_EQ(topic_payload_size(f.topic), static_cast<int>(f.length));
    if (f.topic == kTopicVelCmd) {
      mbot_lcm_msgs::twist2D_t t;
      ASSERT_TRUE(unpack(f.payload, f.length, t));
      if (t.vx == 1234.5f && t.utime >= 0 && t.utime < next_seq) {
        ++delivered_intact;
        if (t.utime <= last_seq) ++out_of_order;
        last_seq = t.utime;
        return;
      }
    }
    ++phantom;
  };
  for (int i = 0; i < kFrames; ++i) {
    const uint64_t kind = rng.next_u64() % 10;
    std::size_t n = 0;
    if (kind < 5) {  // intact, numbered
      mbot_lcm_msgs::twist2D_t t{};
      t.utime = next_seq++;
      t.vx = 1234.5f;
      n = encode_message_frame(kTopicVelCmd, t, frame, sizeof frame);
      ++intact_sent;
    } else if (kind == 5) {  // valid checksums, random (mostly unknown) topic and random length
      const std::size_t len = rng.next_u64() % 100;
      for (std::size_t k = 0; k < len; ++k) payload[k] = static_cast<uint8_t>(rng.next_u64());
      n = encode_frame(static_cast<uint16_t>(rng.next_u64()), payload, len, frame, sizeof frame);
    } else if (kind == 6 || kind == 7) {  // a frame with a flipped byte or cut short
      mbot_lcm_msgs::mbot_imu_t imu{};
      imu.utime = static_cast<int64_t>(rng.next_u64());
      n = encode_message_frame(kTopicImu, imu, frame, sizeof frame);
      if (kind == 6)
        frame[rng.next_u64() % n] ^= static_cast<uint8_t>(1u << (rng.next_u64() % 8));
      else
        n = rng.next_u64() % n;
    } else {  // noise, biased towards sync and version bytes
      n = rng.next_u64() % 40;
      for (std::size_t k = 0; k < n; ++k) {
        const uint64_t r = rng.next_u64();
        frame[k] = (r & 7) == 0 ? kSyncByte : (r & 7) == 1 ? kVersionByte : static_cast<uint8_t>(r >> 8);
      }
    }
    chunk.insert(chunk.end(), frame, frame + n);
    if (chunk.size() > 60000 || i == kFrames - 1) {
      // Random chunking, as reads from a tty come.
      std::size_t pos = 0;
      while (pos < chunk.size()) {
        const std::size_t take = std::min<std::size_t>(chunk.size() - pos, 1 + rng.next_u64() % 300);
        decoder.feed(chunk.data() + pos, take, on_frame);
        pos += take;
      }
      chunk.clear();
    }
  }
  const DecoderStats& s = decoder.stats();
  EXPECT_EQ(s.bytes_in, delivered_bytes + s.bytes_discarded + s.bytes_in_dropped_frames + decoder.buffered());
  EXPECT_EQ(out_of_order, 0);
  // An intact frame can only be lost when a truncated frame or noise just before it forms a
  // header whose announced payload swallows it and then happens to pass its checksum: rare.
  EXPECT_GE(delivered_intact, intact_sent * 995 / 1000);
  EXPECT_LE(phantom, s.unknown_topic + s.bad_length + 10);
  EXPECT_GT(s.unknown_topic, 50'000u);
  EXPECT_GT(s.bad_payload_checksum + s.bad_header_checksum, 50'000u);
  std::printf("[ figures ] %d frames, %llu bytes: %lld of %lld intact frames delivered, discarded %llu bytes, "
              "unknown_topic %llu, bad_length %llu, bad checksums %llu, bad_version %llu, oversize %llu\n",
              kFrames, static_cast<unsigned long long>(s.bytes_in), static_cast<long long>(delivered_intact),
              static_cast<long long>(intact_sent), static_cast<unsigned long long>(s.bytes_discarded),
              static_cast<unsigned long long>(s.unknown_topic), static_cast<unsigned long long>(s.bad_length),
              static_cast<unsigned long long>(s.bad_payload_checksum + s.bad_header_checksum),
              static_cast<unsigned long long>(s.bad_version), static_cast<unsigned long long>(s.oversize_length));
}

#include "firmware/emu/emulated_pico.hpp"

// Well-framed commands with random payloads (NaN, inf, huge tick counts and stamps) into the whole
// emulated board: it keeps running, its duties stay in [-1, 1] and its telemetry stays decodable.
TEST(DecoderFuzz, RandomCommandPayloadsNeverBreakTheBoard) {
  botlab::plant::Rng rng(77);
  botlab::firmware::EmulatedPico pico(botlab::firmware::FirmwareParams{}, botlab::firmware::Geometry{},
                                      botlab::firmware::table2_calibration(), botlab::plant::PlantParams{}, 3);
  const uint16_t topics[] = {kTopicTimesync, kTopicVelCmd, kTopicMotorVelCmd, kTopicMotorPwmCmd, kTopicOdometryReset,
                             kTopicEncodersReset, kTopicOdometry};
  uint8_t frame[kMaxFrameBytes], payload[kMaxPayloadBytes];
  uint8_t out[FirmwareLink::kMaxTelemetryBytes];
  FrameDecoder host;
  uint64_t frames_back = 0;
  for (int i = 0; i < 100'000; ++i) {
    const uint16_t topic = topics[rng.next_u64() % std::size(topics)];
    const int len = topic_payload_size(topic);
    for (int k = 0; k < len; ++k) payload[k] = static_cast<uint8_t>(rng.next_u64());
    if (rng.next_u64() % 4 == 0) {  // special floats in the velocity fields
      const float specials[] = {NAN, INFINITY, -INFINITY, 1e30f, -0.0f};
      const float f = specials[rng.next_u64() % 5];
      std::memcpy(payload + 8, &f, 4);
    }
    const std::size_t n = encode_frame(topic, payload, static_cast<std::size_t>(len), frame, sizeof frame);
    pico.receive(frame, n);
    if (i % 10 == 0) {
      const std::size_t m = pico.tick(1.0 / 220.0, out, sizeof out);
      host.feed(out, m, [&](const Frame&) { ++frames_back; });
      const auto& pwm = pico.firmware().telemetry().motor_pwm.pwm;
      for (float d : pwm) ASSERT_TRUE(std::isfinite(d) && d >= -1.0f && d <= 1.0f);
    }
  }
  EXPECT_EQ(host.stats().errors(), 0u);
  EXPECT_GT(frames_back, 60'000u);
  EXPECT_TRUE(std::isfinite(pico.plant().state().pose.x));
}
