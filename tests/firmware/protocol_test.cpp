#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "firmware/protocol/frame.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/topics.hpp"

using namespace botlab::protocol;
namespace msgs = mbot_lcm_msgs;

namespace {
std::vector<uint8_t> hex(const char* text) {
  std::vector<uint8_t> out;
  unsigned v;
  int n;
  while (std::sscanf(text, " %2x%n", &v, &n) == 1) {
    out.push_back(static_cast<uint8_t>(v));
    text += n;
  }
  return out;
}
template <class Msg>
std::vector<uint8_t> frame_of(uint16_t topic, const Msg& m) {
  std::vector<uint8_t> out(kMaxFrameBytes);
  out.resize(encode_message_frame(topic, m, out.data(), out.size()));
  return out;
}
struct Collected {
  std::vector<std::pair<uint16_t, std::vector<uint8_t>>> frames;
  void feed(FrameDecoder& d, const std::vector<uint8_t>& bytes) {
    d.feed(bytes.data(), bytes.size(), [this](const Frame& f) {
      frames.emplace_back(f.topic, std::vector<uint8_t>(f.payload, f.payload + f.length));
    });
  }
};
}  // namespace

TEST(Protocol, WorkedExampleVelCmdByteForByte) {
  msgs::twist2D_t t{};
  t.utime = 1700000000000000;
  t.vx = 0.25f;
  t.vy = 0.0f;
  t.wz = 0.5f;
  EXPECT_EQ(frame_of(kTopicVelCmd, t),
            hex("ff fe 14 00 eb d6 00 00 40 1e 18 24 0a 06 00 00 00 80 3e 00 00 00 00 00 00 00 3f 82"));
}

TEST(Protocol, WorkedExampleTimesyncByteForByte) {
  msgs::timestamp_t t;
  t.utime = 1700000000000000;
  EXPECT_EQ(frame_of(kTopicTimesync, t), hex("ff fe 08 00 f7 c9 00 00 40 1e 18 24 0a 06 00 8c"));
}

TEST(Protocol, DecodesTheWorkedExamples) {
  FrameDecoder d;
  Collected c;
  c.feed(d, hex("ff fe 14 00 eb d6 00 00 40 1e 18 24 0a 06 00 00 00 80 3e 00 00 00 00 00 00 00 3f 82"
                " ff fe 08 00 f7 c9 00 00 40 1e 18 24 0a 06 00 8c"));
  ASSERT_EQ(c.frames.size(), 2u);
  msgs::twist2D_t t;
  ASSERT_TRUE(unpack(c.frames[0].second.data(), c.frames[0].second.size(), t));
  EXPECT_EQ(t.utime, 1700000000000000);
  EXPECT_EQ(t.vx, 0.25f);
  EXPECT_EQ(t.wz, 0.5f);
  EXPECT_EQ(c.frames[1].first, kTopicTimesync);
  EXPECT_EQ(d.stats().frames_ok, 2u);
  EXPECT_EQ(d.stats().errors(), 0u);
  EXPECT_EQ(d.stats().bytes_discarded, 0u);
}

TEST(Protocol, PayloadSizesMatchTheTopicTable) {
  EXPECT_EQ(kPayloadSize<msgs::timestamp_t>, 8u);
  EXPECT_EQ(kPayloadSize<msgs::pose2D_t>, 20u);
  EXPECT_EQ(kPayloadSize<msgs::mbot_imu_t>, 76u);
  EXPECT_EQ(kPayloadSize<msgs::mbot_encoders_t>, 48u);
  EXPECT_EQ(kPayloadSize<msgs::mbot_analog_t>, 32u);
  EXPECT_EQ(topic_payload_size(kTopicImu), 76);
  EXPECT_EQ(topic_payload_size(kTopicEncodersReset), 48);
  EXPECT_EQ(topic_payload_size(999), -1);
  EXPECT_EQ(std::size(kTopics), 13u);
}

TEST(Protocol, EveryMessageRoundTripsFieldByField) {
  msgs::mbot_imu_t imu{};
  imu.utime = -5;
  for (int i = 0; i < 3; ++i) imu.gyro[i] = 0.1f * i, imu.accel[i] = 1.0f + i, imu.mag[i] = -3.0f * i, imu.angles_rpy[i] = 2.0f * i;
  for (int i = 0; i < 4; ++i) imu.angles_quat[i] = 0.25f * i;
  imu.temp = 36.6f;
  uint8_t buf[76];
  pack(imu, buf);
  // Field order: utime first, then gyro[0] at offset 8, temp last at 72.
  float f;
  std::memcpy(&f, buf + 72, 4);
  EXPECT_EQ(f, 36.6f);
  msgs::mbot_imu_t back{};
  ASSERT_TRUE(unpack(buf, 76, back));
  EXPECT_EQ(std::memcmp(&back.gyro, &imu.gyro, sizeof imu.gyro), 0);
  EXPECT_EQ(back.angles_quat[3], 0.75f);
  EXPECT_EQ(back.utime, -5);
  EXPECT_FALSE(unpack(buf, 75, back));

  msgs::mbot_encoders_t e{};
  e.utime = 42;
  e.ticks[0] = -1234567890123;
  e.ticks[1] = 7;
  e.delta_ticks[2] = -9;
  e.delta_time = 4545;
  uint8_t eb[48];
  pack(e, eb);
  EXPECT_EQ(eb[8], static_cast<uint8_t>(static_cast<uint64_t>(e.ticks[0]) & 0xff));
  EXPECT_EQ(eb[44], 4545 & 0xff);
  msgs::mbot_encoders_t eback{};
  ASSERT_TRUE(unpack(eb, 48, eback));
  EXPECT_EQ(eback.ticks[0], e.ticks[0]);
  EXPECT_EQ(eback.delta_ticks[2], -9);
  EXPECT_EQ(eback.delta_time, 4545);

  msgs::mbot_analog_t a{};
  a.raw[3] = -2;
  a.volts[3] = 11.1f;
  uint8_t ab[32];
  pack(a, ab);
  msgs::mbot_analog_t aback{};
  ASSERT_TRUE(unpack(ab, 32, aback));
  EXPECT_EQ(aback.raw[3], -2);
  EXPECT_EQ(aback.volts[3], 11.1f);

  msgs::pose2D_t p{};
  p.utime = 1, p.x = 1.5f, p.y = -2.5f, p.theta = 3.0f;
  uint8_t pb[20];
  pack(p, pb);
  msgs::pose2D_t pback{};
  ASSERT_TRUE(unpack(pb, 20, pback));
  EXPECT_EQ(pback.y, -2.5f);
  msgs::mbot_motor_pwm_t pw{};
  pw.pwm[1] = -0.5f;
  pack(pw, pb);
  msgs::mbot_motor_pwm_t pwback{};
  ASSERT_TRUE(unpack(pb, 20, pwback));
  EXPECT_EQ(pwback.pwm[1], -0.5f);
  msgs::mbot_motor_vel_t mv{};
  mv.velocity[0] = 6.0f;
  pack(mv, pb);
  msgs::mbot_motor_vel_t mvback{};
  ASSERT_TRUE(unpack(pb, 20, mvback));
  EXPECT_EQ(mvback.velocity[0], 6.0f);
}

TEST(Protocol, ResyncsAfterGarbageAndCountsIt) {
  msgs::timestamp_t t;
  t.utime = 99;
  const auto good = frame_of(kTopicTimesync, t);
  std::vector<uint8_t> stream = {0x00, 0x13, 0xff, 0xff, 0xfe, 0x01};  // noise, a false sync, a torn header
  stream.insert(stream.end(), good.begin(), good.end());
  stream.push_back(0x55);
  stream.insert(stream.end(), good.begin(), good.end());
  FrameDecoder d;
  Collected c;
  c.feed(d, stream);
  EXPECT_EQ(c.frames.size(), 2u);
  EXPECT_EQ(d.stats().bytes_discarded, 7u);
  EXPECT_GE(d.stats().bad_version, 1u);
}

TEST(Protocol, FindsAValidFrameHiddenBehindAFalseHeader) {
  // A garbage header that passes its checksum and announces 30 bytes for topic 214 (20 bytes):
  // the length proves it false at once and the rescan finds the real frames behind it.
  std::vector<uint8_t> stream = {0xff, 0xfe, 30, 0, static_cast<uint8_t>(255 - 30), 0xd6, 0x00};
  msgs::twist2D_t tw{};
  tw.vx = 1.0f;
  const auto good = frame_of(kTopicVelCmd, tw);
  stream.insert(stream.end(), good.begin(), good.end());
  stream.insert(stream.end(), good.begin(), good.end());
  FrameDecoder d;
  Collected c;
  c.feed(d, stream);
  EXPECT_EQ(c.frames.size(), 2u);
  EXPECT_EQ(d.stats().bad_length, 1u);
  EXPECT_EQ(d.stats().bad_payload_checksum, 0u);
  EXPECT_EQ(d.stats().bytes_discarded, 7u);
}

TEST(Protocol, CountsUnknownTopicsBadLengthsAndBadChecksums) {
  std::vector<uint8_t> out(64);
  uint8_t payload[20] = {};
  std::vector<uint8_t> stream;
  auto add = [&](uint16_t topic, std::size_t n) {
    const std::size_t k = encode_frame(topic, payload, n, out.data(), out.size());
    stream.insert(stream.end(), out.begin(), out.begin() + static_cast<long>(k));
  };
  add(999, 4);            // unknown topic, valid checksums
  add(kTopicVelCmd, 12);  // wrong length for 214
  add(kTopicVelCmd, 20);  // good
  add(kTopicVelCmd, 20);
  stream[stream.size() - 1] ^= 0x01;  // corrupt the last frame's payload checksum
  add(kTopicVelCmd, 20);
  stream[stream.size() - 28 + 4] ^= 0x10;  // corrupt its header checksum
  FrameDecoder d;
  Collected c;
  c.feed(d, stream);
  EXPECT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(d.stats().unknown_topic, 1u);
  EXPECT_EQ(d.stats().bad_length, 1u);
  EXPECT_EQ(d.stats().bad_payload_checksum, 1u);
  EXPECT_EQ(d.stats().bad_header_checksum, 1u);
}

TEST(Protocol, ByteAtATimeEqualsWholeBuffer) {
  msgs::twist2D_t tw{};
  std::vector<uint8_t> stream;
  for (int i = 0; i < 50; ++i) {
    tw.utime = i;
    const auto f = frame_of(kTopicVelCmd, tw);
    stream.insert(stream.end(), f.begin(), f.end());
    if (i % 7 == 0) stream.push_back(0xff);
  }
  FrameDecoder whole, bytewise;
  Collected a, b;
  a.feed(whole, stream);
  for (uint8_t byte : stream) b.feed(bytewise, {byte});
  ASSERT_EQ(a.frames.size(), 50u);
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(whole.stats().bytes_discarded, bytewise.stats().bytes_discarded);
}

TEST(Protocol, OversizeLengthIsGarbageNotAWait) {
  std::vector<uint8_t> stream = {0xff, 0xfe, 0xff, 0xff, 0x01};  // N = 65535, header checksum ok
  msgs::timestamp_t t;
  t.utime = 5;
  const auto good = frame_of(kTopicTimesync, t);
  stream.insert(stream.end(), good.begin(), good.end());
  FrameDecoder d;
  Collected c;
  c.feed(d, stream);
  EXPECT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(d.stats().oversize_length, 1u);
}

TEST(Protocol, EncodeRefusesTooSmallBuffers) {
  uint8_t out[10];
  uint8_t payload[8] = {};
  EXPECT_EQ(encode_frame(201, payload, 8, out, sizeof out), 0u);
  EXPECT_EQ(encode_frame(201, nullptr, 8, out, 64), 0u);
  EXPECT_EQ(encode_frame(201, nullptr, 0, out, sizeof out), 8u);
}
