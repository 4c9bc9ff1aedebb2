// An exception thrown by a subscription callback (a hostile message tripping a check deep down,
// bad_alloc on an absurd size) must not unwind through LCM's C code or out of handle_timeout: it
// is caught and counted per channel, and the bus keeps delivering. Plus the in-process fuzz of the
// controller and the bridge logic (runs under ASan + UBSan in CI).
#include <gtest/gtest.h>

#include <mbot_lcm_msgs/path2D_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/timestamp_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include <cmath>
#include <new>
#include <optional>
#include <stdexcept>

#include "common/channels.hpp"
#include "common/lcm_bus.hpp"
#include "common/lcm_codec.hpp"
#include "faults/lcm_fuzzer.hpp"
#include "firmware/host/bridge.hpp"
#include "firmware/protocol/topics.hpp"
#include "motion/motion_node.hpp"
#include "motion/paths.hpp"

using namespace botlab;

namespace {
template <class Msg>
std::optional<Msg> decode(Msg, const std::vector<uint8_t>& bytes) {
  return decode_message<Msg>(bytes.data(), static_cast<int64_t>(bytes.size()));
}

void pump(LcmBus& bus) {
  while (bus.handle_timeout(0) > 0) {
  }
}
}  // namespace

TEST(LcmBusFaults, ThrowingHandlersAreCountedAndTheBusGoesOn) {
  LcmBus bus("memq://");
  int good = 0;
  bus.subscribe_raw("THROWS", [](const void*, int64_t) { throw std::runtime_error("hostile"); });
  bus.subscribe_raw("BAD_ALLOC", [](const void*, int64_t) { throw std::bad_alloc(); });
  bus.subscribe_raw("INT", [](const void*, int64_t) { throw 42; });
  bus.subscribe<mbot_lcm_msgs::timestamp_t>("GOOD", [&](const mbot_lcm_msgs::timestamp_t&) { ++good; });
  const uint8_t x[] = {1, 2, 3};
  mbot_lcm_msgs::timestamp_t t{};
  for (int i = 0; i < 3; ++i) {
    bus.publish_raw("THROWS", x, sizeof x);
    bus.publish_raw("BAD_ALLOC", x, sizeof x);
    bus.publish_raw("INT", x, sizeof x);
    bus.publish("GOOD", t);
  }
  EXPECT_NO_THROW(pump(bus));
  EXPECT_EQ(good, 3);
  EXPECT_EQ(bus.total_handler_exceptions(), 9);
  EXPECT_EQ(bus.handler_exceptions().at("THROWS"), 3);
  EXPECT_EQ(bus.handler_exceptions().at("INT"), 3);
}

TEST(LcmBusFaults, FuzzedMessagesIntoTheControllerLogic) {
  motion::MotionNode node;
  faults::LcmFuzzer fz(11);
  const int64_t now = 1'700'000'000'000'000;
  const auto path = encode_message(motion::to_path_message({{0, 0, 0}, {0.5, 0, 0}, {0.5, 0.5, 1}}, now));
  mbot_lcm_msgs::pose2D_t p{};
  p.utime = now;
  p.x = 0.1f;
  const auto pose = encode_message(p);
  mbot_lcm_msgs::timestamp_t ts{};
  ts.utime = now;
  const auto sync = encode_message(ts);
  const PlausibleLimits limits;
  for (int i = 0; i < 10'000; ++i) {
    const int64_t t = now + i * 1000;
    switch (i % 4) {
      case 0:
        if (auto m = decode(mbot_lcm_msgs::path2D_t{}, fz.mutate(path, t))) node.on_path(*m, t);
        break;
      case 1:
        if (auto m = decode(mbot_lcm_msgs::pose2D_t{}, fz.mutate(pose, t))) node.on_slam_pose(*m, t);
        break;
      case 2:
        if (auto m = decode(mbot_lcm_msgs::pose2D_t{}, fz.mutate(pose, t))) node.on_odometry(*m, t);
        break;
      default:
        if (auto m = decode(mbot_lcm_msgs::timestamp_t{}, fz.mutate(sync, t))) node.on_timesync(*m, t);
        break;
    }
    if (const auto cmd = node.tick(t)) {
      ASSERT_TRUE(limits.velocity(cmd->vx, cmd->vy, cmd->wz)) << "message " << i;
      ASSERT_LE(std::abs(cmd->vx), node.params().carrot.max_speed + 1e-6);
    }
  }
  // Still answers a good path.
  node.on_timesync(ts, now);
  EXPECT_TRUE(node.on_path(motion::to_path_message({{0, 0, 0}, {1, 0, 0}}, now + 99), now).has_value());
}

TEST(LcmBusFaults, FuzzedCommandsIntoTheBridge) {
  LcmBus bus("memq://");
  int64_t written = 0;
  firmware::BridgeCore core(bus, [&](const uint8_t*, std::size_t) {
    ++written;
    return true;
  });
  core.subscribe_commands();
  faults::LcmFuzzer fz(12);
  mbot_lcm_msgs::twist2D_t v{};
  v.vx = 0.2f;
  const auto vel = encode_message(v);
  mbot_lcm_msgs::timestamp_t ts{};
  const auto sync = encode_message(ts);
  for (int i = 0; i < 10'000; ++i) {
    const auto m = fz.mutate(i % 2 ? vel : sync, 0);
    bus.publish_raw(i % 2 ? channels::kVelCmd : channels::kTimesync, m.data(), static_cast<int64_t>(m.size()));
    if (i % 100 == 99) pump(bus);
  }
  pump(bus);
  EXPECT_EQ(static_cast<int64_t>(core.counters().frames_out + core.counters().lcm_decode_failures), 10'000);
  const uint64_t before = core.counters().frames_out;
  bus.publish(channels::kVelCmd, v);
  pump(bus);
  EXPECT_EQ(core.counters().frames_out, before + 1);
  EXPECT_EQ(bus.total_handler_exceptions(), 0);
}
