// An exception thrown by a subscription callback (a hostile message tripping a check deep down,
// bad_alloc on an absurd size) must not unwind through LCM's C code or out of handle_timeout: it
// is caught and counted per channel, and the bus keeps delivering. Plus the in-process fuzz of the
// controller and the bridge logic (runs under ASan + UBSan in CI).
#include <gtest/gtest.h>

#include <mbot_lcm_msgs/mbot_cone_array_t.hpp>
#include <mbot_lcm_msgs/mbot_message_received_t.hpp>
#include <mbot_lcm_msgs/mbot_slam_reset_t.hpp>
#include <mbot_lcm_msgs/path2D_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/timestamp_t.hpp>
#include <mbot_lcm_msgs/slam_status_t.hpp>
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

// Overwrites the big-endian int32 at `offset`.
void put_int32(std::vector<uint8_t>& b, size_t offset, int32_t v) {
  const auto u = static_cast<uint32_t>(v);
  for (int k = 0; k < 4; ++k) b[offset + static_cast<size_t>(k)] = static_cast<uint8_t>(u >> (24 - 8 * k));
}

// lcm-gen's string decoder copies length - 1 bytes computed in int: a length of 0 or INT32_MIN
// would copy gigabytes (a crash found by the process fuzzer). Each is a clean decode failure.
TEST(LcmCodecFaults, StringLengthsBelowOneAreRejected) {
  mbot_lcm_msgs::mbot_message_received_t ack{};
  ack.channel = "CONTROLLER_PATH";
  mbot_lcm_msgs::slam_status_t status{};
  status.map_path = "/tmp/map.map";
  mbot_lcm_msgs::mbot_slam_reset_t reset{};
  reset.slam_map_location = "/tmp/map.map";
  mbot_lcm_msgs::mbot_cone_array_t cones{};
  cones.array_size = 2;
  cones.detections.resize(2);
  cones.detections[0].name = "red_cone";
  cones.detections[1].name = "blue_cone";
  auto ack_b = encode_message(ack), status_b = encode_message(status), reset_b = encode_message(reset),
       cones_b = encode_message(cones);
  ASSERT_TRUE(decode(ack, ack_b));
  ASSERT_TRUE(decode(status, status_b));
  ASSERT_TRUE(decode(reset, reset_b));
  ASSERT_TRUE(decode(cones, cones_b));
  EXPECT_EQ(decode(cones, cones_b)->detections[1].name, "blue_cone");
  const size_t second_cone = 8 + 8 + 4 + 4 + 9 + 48;  // after the first name ("red_cone" + NUL) and pose
  for (const int32_t bad : {0, -1, INT32_MIN, INT32_MAX}) {
    SCOPED_TRACE(bad);
    auto a = ack_b, st = status_b, r = reset_b, c0 = cones_b, c1 = cones_b;
    put_int32(a, 24, bad);
    put_int32(st, 20, bad);
    put_int32(r, 20, bad);
    put_int32(c0, 20, bad);
    put_int32(c1, second_cone, bad);
    EXPECT_FALSE(decode(ack, a));
    EXPECT_FALSE(decode(status, st));
    EXPECT_FALSE(decode(reset, r));
    EXPECT_FALSE(decode(cones, c0));
    EXPECT_FALSE(decode(cones, c1));
  }
}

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
