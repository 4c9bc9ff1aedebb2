// The firmware on a byte stream, in-process: frames in, telemetry frames out.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "firmware/plant/plant.hpp"
#include "firmware/protocol/firmware_link.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/topics.hpp"

using namespace botlab;
using namespace botlab::protocol;
namespace msgs = mbot_lcm_msgs;

namespace {
template <class Msg>
std::vector<uint8_t> frame_of(uint16_t topic, const Msg& m) {
  std::vector<uint8_t> out(kMaxFrameBytes);
  out.resize(encode_message_frame(topic, m, out.data(), out.size()));
  return out;
}
}  // namespace

TEST(FirmwareLink, SilentUntilTimesyncThenSevenFramesPerTick) {
  firmware::Firmware fw(firmware::FirmwareParams{}, firmware::Geometry{}, firmware::table2_calibration());
  FirmwareLink link(fw);
  plant::Plant plant;
  uint8_t out[FirmwareLink::kMaxTelemetryBytes];
  fw.step(plant.hardware_inputs(), 1.0 / 220.0);
  EXPECT_EQ(link.encode_telemetry(out, sizeof out), 0u);

  msgs::timestamp_t ts;
  ts.utime = 1'700'000'000'000'000;
  const auto f = frame_of(kTopicTimesync, ts);
  link.receive(f.data(), f.size());
  msgs::twist2D_t cmd{};
  cmd.vx = 0.2f;
  const auto c = frame_of(kTopicVelCmd, cmd);
  link.receive(c.data(), c.size());
  EXPECT_EQ(link.stats().commands_dispatched, 2u);

  std::map<uint16_t, int> seen;
  FrameDecoder host;
  msgs::pose2D_t odo{};
  for (int i = 0; i < 220; ++i) {
    plant.advance(1.0 / 220.0);
    plant.set_duty(fw.step(plant.hardware_inputs(), 1.0 / 220.0).duty);
    const std::size_t n = link.encode_telemetry(out, sizeof out);
    host.feed(out, n, [&](const Frame& fr) {
      ++seen[fr.topic];
      if (fr.topic == kTopicOdometry) {
        ASSERT_TRUE(unpack(fr.payload, fr.length, odo));
      }
    });
    if (i % 20 == 0) link.receive(c.data(), c.size());
  }
  for (uint16_t t : {kTopicEncoders, kTopicOdometry, kTopicImu, kTopicVel, kTopicMotorVel, kTopicAnalogIn,
                     kTopicMotorPwm})
    EXPECT_EQ(seen[t], 220) << t;
  EXPECT_EQ(host.stats().errors(), 0u);
  EXPECT_GT(odo.x, 0.1f);
  EXPECT_GT(odo.utime, ts.utime);
}

TEST(FirmwareLink, PicoTopicsSentToThePicoAreCountedAndDropped) {
  firmware::Firmware fw(firmware::FirmwareParams{}, firmware::Geometry{}, firmware::table2_calibration());
  FirmwareLink link(fw);
  msgs::pose2D_t p{};
  const auto f = frame_of(kTopicOdometry, p);
  link.receive(f.data(), f.size());
  EXPECT_EQ(link.stats().wrong_direction, 1u);
  EXPECT_EQ(link.stats().commands_dispatched, 0u);
  const uint8_t garbage[] = {1, 2, 3, 0xff, 0xfe, 9};
  link.receive(garbage, sizeof garbage);
  EXPECT_GE(link.decoder_stats().bytes_discarded, 3u);
}
