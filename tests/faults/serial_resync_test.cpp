// A false header with a valid header checksum announcing a long payload must not hold back the
// good frames behind it: the topic and its length prove it false as soon as its 7 header bytes are
// in, and decoding resynchronises at the next valid header. Each good frame is delivered when its
// last byte arrives.
#include <gtest/gtest.h>

#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <cstdint>
#include <vector>

#include "firmware/protocol/frame.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/topics.hpp"

using namespace botlab::protocol;

namespace {

std::vector<uint8_t> odometry_frame(int64_t seq) {
  mbot_lcm_msgs::pose2D_t p{};
  p.utime = seq;
  p.x = 1.5f;
  std::vector<uint8_t> out(kMaxFrameBytes);
  out.resize(encode_message_frame(kTopicOdometry, p, out.data(), out.size()));
  return out;
}

std::vector<uint8_t> fake_header(uint16_t topic, uint16_t length) {
  const uint8_t len_lo = static_cast<uint8_t>(length & 0xff), len_hi = static_cast<uint8_t>(length >> 8);
  return {kSyncByte, kVersionByte, len_lo, len_hi, static_cast<uint8_t>(255 - ((len_lo + len_hi) % 256)),
          static_cast<uint8_t>(topic & 0xff), static_cast<uint8_t>(topic >> 8)};
}

// Feeds the fake header, then 37 good frames one at a time; returns how many frames had been
// delivered right after each good frame's last byte.
std::vector<int> delivered_after_each(const std::vector<uint8_t>& fake, FrameDecoder& d) {
  int delivered = 0;
  std::vector<int> after;
  auto on_frame = [&](const Frame& f) {
    mbot_lcm_msgs::pose2D_t p{};
    ASSERT_EQ(f.topic, kTopicOdometry);
    ASSERT_TRUE(unpack(f.payload, f.length, p));
    EXPECT_EQ(p.utime, delivered);  // in order, none skipped
    ++delivered;
  };
  d.feed(fake.data(), fake.size(), on_frame);
  for (int k = 0; k < 37; ++k) {
    const auto f = odometry_frame(k);
    d.feed(f.data(), f.size(), on_frame);
    after.push_back(delivered);
  }
  return after;
}

}  // namespace

TEST(SerialResync, FalseHeaderOfAKnownTopicAnnouncing1024Bytes) {
  FrameDecoder d;
  const auto after = delivered_after_each(fake_header(kTopicOdometry, 1024), d);
  for (int k = 0; k < 37; ++k) EXPECT_EQ(after[static_cast<size_t>(k)], k + 1) << "good frame " << k << " held back";
  EXPECT_EQ(d.stats().frames_ok, 37u);
  EXPECT_EQ(d.stats().bad_length, 1u);
  EXPECT_EQ(d.stats().bytes_discarded, 7u);
  EXPECT_EQ(d.buffered(), 0u);
}

TEST(SerialResync, FalseHeaderOfAnUnknownTopicAnnouncing1024Bytes) {
  FrameDecoder d;
  const auto after = delivered_after_each(fake_header(999, 1024), d);
  for (int k = 0; k < 37; ++k) EXPECT_EQ(after[static_cast<size_t>(k)], k + 1) << "good frame " << k << " held back";
  EXPECT_EQ(d.stats().unknown_topic, 1u);
  EXPECT_EQ(d.buffered(), 0u);
}

TEST(SerialResync, FalseHeaderOverlappingAGoodFrameLosesAtMostThatFrame) {
  // The fake header's topic bytes are the start of a good frame (the header is torn): at most the
  // frame it overlaps is lost, the following 36 arrive on time.
  FrameDecoder d;
  int delivered = 0;
  auto on_frame = [&](const Frame&) { ++delivered; };
  std::vector<uint8_t> stream = {kSyncByte, kVersionByte, 0x00, 0x04, static_cast<uint8_t>(255 - 4)};
  const auto first = odometry_frame(0);
  stream.insert(stream.end(), first.begin(), first.end());
  d.feed(stream.data(), stream.size(), on_frame);
  for (int k = 1; k < 37; ++k) {
    const auto f = odometry_frame(k);
    d.feed(f.data(), f.size(), on_frame);
    EXPECT_GE(delivered, k) << "frame " << k << " held back";
  }
  EXPECT_GE(delivered, 36);
}
