// BridgeCore on memq:// LCM: frames from the Pico become LCM messages, LCM commands become frames.
#include <gtest/gtest.h>

#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include <vector>

#include "common/channels.hpp"
#include "common/lcm_bus.hpp"
#include "firmware/host/bridge.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/topics.hpp"

using namespace botlab;
using namespace botlab::firmware;
using namespace botlab::protocol;

namespace {
void pump(LcmBus& bus) {
  while (bus.handle_timeout(0) > 0) {
  }
}
}  // namespace

TEST(Bridge, PicoFramesArePublishedOnTheirChannels) {
  LcmBus bus("memq://");
  BridgeCore core(bus, [](const uint8_t*, std::size_t) { return true; });
  int got = 0;
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kOdometry, [&](const mbot_lcm_msgs::pose2D_t& p) {
    EXPECT_FLOAT_EQ(p.x, 1.25f);
    ++got;
  });
  mbot_lcm_msgs::pose2D_t p{};
  p.x = 1.25f;
  uint8_t buf[64];
  const std::size_t n = encode_message_frame(kTopicOdometry, p, buf, sizeof buf);
  const uint8_t junk[] = {0x01, 0xff, 0x00};
  core.on_serial_bytes(junk, sizeof junk);
  core.on_serial_bytes(buf, n);
  // A host->Pico topic coming from the Pico is dropped and counted.
  mbot_lcm_msgs::twist2D_t t{};
  const std::size_t m = encode_message_frame(kTopicVelCmd, t, buf, sizeof buf);
  core.on_serial_bytes(buf, m);
  pump(bus);
  EXPECT_EQ(got, 1);
  EXPECT_EQ(core.counters().frames_in, 1u);
  EXPECT_EQ(core.counters().wrong_direction_in, 1u);
  EXPECT_EQ(core.decoder_stats().bytes_discarded, 3u);
  EXPECT_NE(core.counters_line().find("bytes_discarded=3"), std::string::npos);
}

TEST(Bridge, CommandsAndTimesyncAreForwardedMalformedOnesCounted) {
  LcmBus bus("memq://");
  std::vector<uint8_t> wire;
  BridgeCore core(bus, [&](const uint8_t* d, std::size_t n) {
    wire.insert(wire.end(), d, d + n);
    return true;
  });
  core.subscribe_commands();
  mbot_lcm_msgs::twist2D_t cmd{};
  cmd.utime = 1700000000000000;
  cmd.vx = 0.25f;
  cmd.wz = 0.5f;
  bus.publish(channels::kVelCmd, cmd);
  core.publish_timesync(1700000000000000);
  const uint8_t garbage[5] = {1, 2, 3, 4, 5};
  bus.publish_raw(channels::kMotorPwmCmd, garbage, sizeof garbage);
  pump(bus);
  const std::vector<uint8_t> expected = {0xff, 0xfe, 0x14, 0x00, 0xeb, 0xd6, 0x00, 0x00, 0x40, 0x1e, 0x18, 0x24, 0x0a, 0x06,
                                         0x00, 0x00, 0x00, 0x80, 0x3e, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x3f, 0x82,
                                         0xff, 0xfe, 0x08, 0x00, 0xf7, 0xc9, 0x00, 0x00, 0x40, 0x1e, 0x18, 0x24, 0x0a, 0x06,
                                         0x00, 0x8c};
  EXPECT_EQ(wire, expected);
  EXPECT_EQ(core.counters().frames_out, 2u);
  EXPECT_EQ(core.counters().lcm_decode_failures, 1u);
}

TEST(Bridge, WriteFailuresAreCounted) {
  LcmBus bus("memq://");
  BridgeCore core(bus, [](const uint8_t*, std::size_t) { return false; });
  core.subscribe_commands();
  mbot_lcm_msgs::twist2D_t cmd{};
  bus.publish(channels::kVelCmd, cmd);
  pump(bus);
  EXPECT_EQ(core.counters().write_failures, 1u);
  EXPECT_EQ(core.counters().frames_out, 0u);
}
