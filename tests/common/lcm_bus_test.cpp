#include <gtest/gtest.h>

#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <cstdlib>

#include "common/channels.hpp"
#include "common/lcm_bus.hpp"
#include "common/lcm_url.hpp"

using namespace botlab;

TEST(LcmUrl, FlagThenEnvironmentThenDefault) {
  ::unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(resolve_lcm_url(""), "udpm://239.255.76.67:7667?ttl=0");
  ::setenv("LCM_DEFAULT_URL", "memq://", 1);
  EXPECT_EQ(resolve_lcm_url(""), "memq://");
  EXPECT_EQ(resolve_lcm_url("udpm://239.255.76.67:7700?ttl=0"), "udpm://239.255.76.67:7700?ttl=0");
  ::unsetenv("LCM_DEFAULT_URL");
}

TEST(LcmBus, TypedPublishAndSubscribe) {
  LcmBus bus("memq://");
  int received = 0;
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kSlamPose, [&](const mbot_lcm_msgs::pose2D_t& p) {
    EXPECT_FLOAT_EQ(p.x, 1.5f);
    ++received;
  });
  mbot_lcm_msgs::pose2D_t p;
  p.utime = 1, p.x = 1.5f, p.y = 0, p.theta = 0;
  bus.publish(channels::kSlamPose, p);
  while (bus.handle_timeout(0) > 0) {
  }
  EXPECT_EQ(received, 1);
  EXPECT_EQ(bus.total_decode_failures(), 0);
}

TEST(LcmBus, MalformedMessagesAreCountedNotFatal) {
  LcmBus bus("memq://");
  int received = 0;
  bus.subscribe<mbot_lcm_msgs::lidar_t>(channels::kLidar, [&](const mbot_lcm_msgs::lidar_t&) { ++received; });
  const uint8_t garbage[] = {1, 2, 3, 4, 5};
  bus.publish_raw(channels::kLidar, garbage, sizeof garbage);
  // A lidar_t with the right fingerprint but an absurd, negative array length.
  mbot_lcm_msgs::lidar_t scan;
  scan.utime = 1;
  scan.num_ranges = 0;
  std::vector<uint8_t> buf = encode_message(scan);
  ASSERT_EQ(buf.size(), 20u);
  buf[16] = 0xff, buf[17] = 0xff, buf[18] = 0xff, buf[19] = 0xff;  // num_ranges = -1
  bus.publish_raw(channels::kLidar, buf.data(), static_cast<int64_t>(buf.size()));
  buf[16] = 0x7f;  // num_ranges = huge
  bus.publish_raw(channels::kLidar, buf.data(), static_cast<int64_t>(buf.size()));
  buf[16] = 0x40, buf[19] = 0x01;  // num_ranges * 4 overflows an int to a small number
  bus.publish_raw(channels::kLidar, buf.data(), static_cast<int64_t>(buf.size()));
  bus.publish(channels::kLidar, scan);  // and a good one still gets through
  while (bus.handle_timeout(0) > 0) {
  }
  EXPECT_EQ(received, 1);
  EXPECT_EQ(bus.decode_failures().at(channels::kLidar), 4);
}

TEST(LcmBus, BadUrlIsAnError) { EXPECT_THROW(LcmBus("nonsense://x"), std::runtime_error); }
