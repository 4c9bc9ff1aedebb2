// The RPLidar A1 codec (both ends), the streaming decoders with garbage and resync, and the
// revolution assembler's LIDAR conventions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "rplidar/assembler.hpp"
#include "rplidar/decoder.hpp"
#include "rplidar/protocol.hpp"

using namespace botlab::rplidar;

namespace {

struct Collect : ResponseListener {
  std::vector<RawNode> nodes;
  std::vector<DeviceInfo> infos;
  std::vector<Health> healths;
  int scans = 0;
  void on_node(const RawNode& n) override { nodes.push_back(n); }
  void on_info(const DeviceInfo& i) override { infos.push_back(i); }
  void on_health(const Health& h) override { healths.push_back(h); }
  void on_scan_started() override { ++scans; }
};

template <std::size_t N>
void append(std::vector<uint8_t>& out, const std::array<uint8_t, N>& a) {
  out.insert(out.end(), a.begin(), a.end());
}

std::vector<RawNode> some_nodes(int n) {
  std::vector<RawNode> out;
  for (int i = 0; i < n; ++i) {
    out.push_back(RawNode{i % 100 == 0, static_cast<uint8_t>(i % 64), static_cast<uint16_t>((i * 77) % kMaxAngleQ6),
                          static_cast<uint16_t>(i * 13)});
  }
  return out;
}

}  // namespace

TEST(RplidarProtocol, RequestsAreSyncAndCommand) {
  EXPECT_EQ(encode_request(Command::kStop), (std::array<uint8_t, 2>{0xA5, 0x25}));
  EXPECT_EQ(encode_request(Command::kReset), (std::array<uint8_t, 2>{0xA5, 0x40}));
  EXPECT_EQ(encode_request(Command::kScan), (std::array<uint8_t, 2>{0xA5, 0x20}));
  EXPECT_EQ(encode_request(Command::kGetInfo), (std::array<uint8_t, 2>{0xA5, 0x50}));
  EXPECT_EQ(encode_request(Command::kGetHealth), (std::array<uint8_t, 2>{0xA5, 0x52}));
}

TEST(RplidarProtocol, DescriptorsOnTheWire) {
  EXPECT_EQ(encode_descriptor(scan_descriptor()), (std::array<uint8_t, 7>{0xA5, 0x5A, 0x05, 0x00, 0x00, 0x40, 0x81}));
  EXPECT_EQ(encode_descriptor(health_descriptor()), (std::array<uint8_t, 7>{0xA5, 0x5A, 0x03, 0x00, 0x00, 0x00, 0x06}));
  EXPECT_EQ(encode_descriptor(info_descriptor()), (std::array<uint8_t, 7>{0xA5, 0x5A, 0x14, 0x00, 0x00, 0x00, 0x04}));
  const auto bytes = encode_descriptor(scan_descriptor());
  EXPECT_EQ(decode_descriptor(bytes.data()), scan_descriptor());
  const uint8_t bad[7] = {0xA5, 0x5B, 5, 0, 0, 0x40, 0x81};
  EXPECT_FALSE(decode_descriptor(bad));
}

TEST(RplidarProtocol, NodeBitsAndRoundTrip) {
  // start, quality 15, 90.5 degrees (q6 5792), 1234.25 mm (q2 4937)
  const RawNode n{true, 15, 5792, 4937};
  const auto b = encode_node(n);
  EXPECT_EQ(b[0], (15 << 2) | 0b01);
  EXPECT_EQ(b[1] & 1, 1);  // check bit
  EXPECT_EQ(b[1] >> 1, 5792 & 0x7F);
  EXPECT_EQ(b[2], 5792 >> 7);
  EXPECT_EQ(b[3], 4937 & 0xFF);
  EXPECT_EQ(b[4], 4937 >> 8);
  ASSERT_TRUE(decode_node(b.data()));
  EXPECT_EQ(*decode_node(b.data()), n);
  EXPECT_DOUBLE_EQ(n.angle_deg(), 90.5);
  EXPECT_DOUBLE_EQ(n.distance_m(), 1.23425);
  const RawNode m{false, 63, kMaxAngleQ6, 65535};
  EXPECT_EQ(*decode_node(encode_node(m).data()), m);
}

TEST(RplidarProtocol, NodeCheckBitsReject) {
  auto b = encode_node(RawNode{false, 10, 100, 100});
  auto both = b;
  both[0] |= 0b11;  // start and inverse start both set
  EXPECT_FALSE(decode_node(both.data()));
  auto neither = b;
  neither[0] &= static_cast<uint8_t>(~0b11);
  EXPECT_FALSE(decode_node(neither.data()));
  auto nocheck = b;
  nocheck[1] &= 0xFE;
  EXPECT_FALSE(decode_node(nocheck.data()));
  auto far = encode_node(RawNode{false, 10, 0x7FFF, 100});  // 511.98 degrees
  EXPECT_FALSE(decode_node(far.data()));
}

TEST(RplidarProtocol, InfoAndHealthRoundTrip) {
  DeviceInfo info{24, 29, 1, 7, {}};
  for (int i = 0; i < 16; ++i) info.serial[static_cast<std::size_t>(i)] = static_cast<uint8_t>(i * 17);
  EXPECT_EQ(decode_info(encode_info(info).data()), info);
  EXPECT_EQ(serial_hex(info).substr(0, 6), "001122");
  const Health h{HealthStatus::kError, 0x8001};
  EXPECT_EQ(decode_health(encode_health(h).data()), h);
  EXPECT_EQ(encode_health(h), (std::array<uint8_t, 3>{2, 0x01, 0x80}));
  const uint8_t weird[3] = {7, 0, 0};
  EXPECT_EQ(decode_health(weird).status, HealthStatus::kError);  // unknown status: treat as error
}

TEST(RplidarProtocol, ClockwiseDegreesToCounterClockwiseRadians) {
  constexpr double pi = std::numbers::pi;
  EXPECT_DOUBLE_EQ(ccw_theta(0), 0.0);
  EXPECT_NEAR(ccw_theta(90 * 64), 1.5 * pi, 1e-12);   // 90° clockwise = the robot's right
  EXPECT_NEAR(ccw_theta(270 * 64), 0.5 * pi, 1e-12);  // 270° clockwise = the left
  EXPECT_DOUBLE_EQ(ccw_theta(kMaxAngleQ6), 0.0);
  EXPECT_NEAR(ccw_theta(0, -0.25), 2 * pi - 0.25, 1e-12);
  for (uint16_t q = 0; q < kMaxAngleQ6; q += 97) EXPECT_EQ(angle_q6_from_ccw(ccw_theta(q)), q);
}

TEST(RplidarDecoder, InfoHealthAndScanAcrossAnyChunking) {
  std::vector<uint8_t> stream = {0x00, 0xA5, 0x13, 0xA5};  // garbage, with false syncs
  const Health h{HealthStatus::kWarning, 3};
  const DeviceInfo info{24, 29, 1, 7, {}};
  append(stream, encode_descriptor(health_descriptor()));
  append(stream, encode_health(h));
  append(stream, encode_descriptor(info_descriptor()));
  append(stream, encode_info(info));
  append(stream, encode_descriptor(scan_descriptor()));
  const auto nodes = some_nodes(500);
  for (const auto& n : nodes) append(stream, encode_node(n));
  for (std::size_t chunk : {std::size_t{1}, std::size_t{3}, std::size_t{64}, stream.size()}) {
    SCOPED_TRACE(chunk);
    ResponseDecoder d;
    Collect c;
    for (std::size_t i = 0; i < stream.size(); i += chunk) d.feed(stream.data() + i, std::min(chunk, stream.size() - i), c);
    ASSERT_EQ(c.healths.size(), 1u);
    EXPECT_EQ(c.healths[0], h);
    ASSERT_EQ(c.infos.size(), 1u);
    EXPECT_EQ(c.infos[0], info);
    EXPECT_EQ(c.scans, 1);
    EXPECT_EQ(c.nodes, nodes);
    EXPECT_EQ(d.stats().bytes_discarded, 4u);
    EXPECT_EQ(d.stats().resync_bytes, 0u);
    EXPECT_TRUE(d.in_scan());
  }
}

TEST(RplidarDecoder, CorruptNodeResyncsAndLaterNodesSurvive) {
  std::vector<uint8_t> stream;
  append(stream, encode_descriptor(scan_descriptor()));
  const auto nodes = some_nodes(200);
  for (int i = 0; i < 100; ++i) append(stream, encode_node(nodes[static_cast<std::size_t>(i)]));
  stream.push_back(0x00);  // a lost byte's worth of noise: everything after is shifted by one
  stream.push_back(0xFC);
  for (int i = 100; i < 200; ++i) append(stream, encode_node(nodes[static_cast<std::size_t>(i)]));
  ResponseDecoder d;
  Collect c;
  d.feed(stream.data(), stream.size(), c);
  EXPECT_GE(d.stats().resync_bytes, 2u);
  // The first 100 and, after at most a few false windows, the tail come through unchanged.
  ASSERT_GE(c.nodes.size(), 195u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(c.nodes[static_cast<std::size_t>(i)], nodes[static_cast<std::size_t>(i)]);
  const std::vector<RawNode> tail(c.nodes.end() - 95, c.nodes.end());
  EXPECT_EQ(tail, std::vector<RawNode>(nodes.end() - 95, nodes.end()));
}

TEST(RplidarDecoder, RestartedScanDescriptorInsideTheStream) {
  std::vector<uint8_t> stream;
  append(stream, encode_descriptor(scan_descriptor()));
  for (const auto& n : some_nodes(10)) append(stream, encode_node(n));
  stream.push_back(0x3E);  // half a node, then the lidar restarts
  stream.push_back(0x01);
  append(stream, encode_descriptor(scan_descriptor()));
  for (const auto& n : some_nodes(10)) append(stream, encode_node(n));
  ResponseDecoder d;
  Collect c;
  d.feed(stream.data(), stream.size(), c);
  EXPECT_EQ(c.scans, 2);
  EXPECT_EQ(c.nodes.size(), 20u);
}

TEST(RplidarDecoder, UnknownDescriptorIsSkippedWhole) {
  std::vector<uint8_t> stream;
  append(stream, encode_descriptor(Descriptor{4, SendMode::kSingle, 0x20}));  // e.g. a sample-rate answer
  stream.insert(stream.end(), {0xA5, 0x5A, 0xA5, 0x5A});                   // its payload looks like syncs
  append(stream, encode_descriptor(health_descriptor()));
  append(stream, encode_health(Health{}));
  for (std::size_t chunk : {std::size_t{1}, stream.size()}) {
    ResponseDecoder d;
    Collect c;
    for (std::size_t i = 0; i < stream.size(); i += chunk) d.feed(stream.data() + i, std::min(chunk, stream.size() - i), c);
    EXPECT_EQ(d.stats().unknown_descriptors, 1u);
    EXPECT_EQ(c.healths.size(), 1u);
  }
}

TEST(RplidarRequestDecoder, PlainAndPayloadRequests) {
  std::vector<uint8_t> bytes = {0x11, 0xA5, 0x25, 0xA5, 0x52};
  // A payload request (express scan: A5 82 05 <5 bytes> checksum); and one with a bad checksum.
  std::vector<uint8_t> express = {0xA5, 0x82, 0x05, 0, 0, 0, 0, 0};
  uint8_t x = 0;
  for (uint8_t b : express) x ^= b;
  express.push_back(x);
  bytes.insert(bytes.end(), express.begin(), express.end());
  bytes.insert(bytes.end(), {0xA5, 0x84, 0x01, 0x07, 0x00});
  bytes.insert(bytes.end(), {0xA5, 0x20});
  RequestDecoder d;
  std::vector<Request> out;
  for (uint8_t b : bytes) d.feed(&b, 1, out);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].command, 0x25);
  EXPECT_EQ(out[1].command, 0x52);
  EXPECT_EQ(out[2].command, 0x82);
  EXPECT_EQ(out[2].payload.size(), 5u);
  EXPECT_EQ(out[3].command, 0x20);
  EXPECT_EQ(d.stats().bad_checksums, 1u);
}

TEST(RplidarAssembler, OneMessagePerRevolutionWithTheMbotConventions) {
  RplidarParams p;
  p.min_nodes = 3;
  RevolutionAssembler a(p);
  std::vector<mbot_lcm_msgs::lidar_t> out;
  // 2 nodes before the first start flag (dropped), then 2 revolutions of 8 nodes turning clockwise.
  int64_t t = 1'000'000;
  const auto feed = [&](const RawNode& n) {
    if (auto m = a.add(n, t)) out.push_back(*m);
    t += 500;
  };
  feed(RawNode{false, 10, 300 * 64, 4000});
  feed(RawNode{false, 10, 310 * 64, 4000});
  for (int rev = 0; rev < 3; ++rev) {
    for (int i = 0; i < 8; ++i) {
      const uint16_t q2 = i == 3 ? 0 : static_cast<uint16_t>(4000 + i);  // node 3: no return
      feed(RawNode{i == 0, static_cast<uint8_t>(i == 3 ? 0 : 20), static_cast<uint16_t>((i * 45 + 1) * 64), q2});
    }
  }
  ASSERT_EQ(out.size(), 2u);  // the third revolution has no start flag after it yet
  EXPECT_EQ(a.stats().dropped_partial, 1u);
  const auto& m = out[0];
  ASSERT_EQ(m.num_ranges, 8);
  EXPECT_FLOAT_EQ(m.ranges[0], 1.0f);
  EXPECT_FLOAT_EQ(m.ranges[3], 0.0f);
  EXPECT_FLOAT_EQ(m.intensities[0], 20.0f);
  for (int i = 0; i < 8; ++i) {
    const double expect = std::fmod(2 * std::numbers::pi - (i * 45 + 1) * std::numbers::pi / 180.0, 2 * std::numbers::pi);
    EXPECT_NEAR(m.thetas[static_cast<std::size_t>(i)], expect, 1e-6);
    if (i > 0) {
      EXPECT_GT(m.times[static_cast<std::size_t>(i)], m.times[static_cast<std::size_t>(i - 1)]);  // acquisition order
      EXPECT_LT(m.thetas[static_cast<std::size_t>(i)], m.thetas[static_cast<std::size_t>(i - 1)]);  // clockwise head
    }
  }
  EXPECT_EQ(m.times.front(), 1'001'000);                 // the start node's arrival
  EXPECT_EQ(m.utime, m.times.back());
  EXPECT_LT(m.times.back(), out[1].times.front());
  EXPECT_EQ(out[1].times.front(), 1'001'000 + 8 * 500);  // the next start node's arrival
}

TEST(RplidarAssembler, KeepEveryAndThetaOrder) {
  RplidarParams p;
  p.min_nodes = 3;
  p.keep_every = 2;
  p.order = "theta";
  RevolutionAssembler a(p);
  std::optional<mbot_lcm_msgs::lidar_t> m;
  int64_t t = 0;
  for (int rev = 0; rev < 2; ++rev) {
    for (int i = 0; i < 10; ++i) {
      auto r = a.add(RawNode{i == 0, 5, static_cast<uint16_t>((i * 36 + 2) * 64), 1000}, t += 100);
      if (r) m = r;
    }
  }
  a.add(RawNode{true, 5, 0, 1000}, t += 100);
  ASSERT_TRUE(m);
  ASSERT_EQ(m->num_ranges, 5);
  for (int i = 1; i < 5; ++i) EXPECT_GT(m->thetas[static_cast<std::size_t>(i)], m->thetas[static_cast<std::size_t>(i - 1)]);
  for (int i = 1; i < 5; ++i) EXPECT_LT(m->times[static_cast<std::size_t>(i)], m->times[static_cast<std::size_t>(i - 1)]);
  EXPECT_EQ(m->utime, m->times.front());
}

TEST(RplidarAssembler, ShortAndLongRevolutionsAreDroppedAndCounted) {
  RplidarParams p;
  p.min_nodes = 5;
  p.max_nodes = 20;
  RevolutionAssembler a(p);
  int published = 0;
  const auto rev = [&](int n) {
    for (int i = 0; i < n; ++i) published += a.add(RawNode{i == 0, 5, 0, 100}, i).has_value();
  };
  rev(3);
  rev(50);
  rev(10);
  rev(1);
  EXPECT_EQ(published, 1);
  EXPECT_EQ(a.stats().dropped_short, 1u);
  EXPECT_EQ(a.stats().dropped_long, 1u);
  EXPECT_THROW(RevolutionAssembler(RplidarParams{.keep_every = 0}), std::invalid_argument);
}
