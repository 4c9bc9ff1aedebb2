// The simulator's emulated RPLidar A1 against the driver's own decoder and assembler, in process:
// requests are answered as the A1 answers them, the scan streams one node per sample with the head
// turning clockwise, and the resulting LIDAR sees the room where it is.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "rplidar/assembler.hpp"
#include "rplidar/decoder.hpp"
#include "sim/rplidar_emulator.hpp"

using namespace botlab;
using namespace botlab::rplidar;

namespace {

struct Host : ResponseListener {
  ResponseDecoder decoder;
  RevolutionAssembler assembler{RplidarParams{}};
  std::vector<mbot_lcm_msgs::lidar_t> scans;
  std::vector<RawNode> nodes;
  std::vector<Health> healths;
  std::vector<DeviceInfo> infos;
  int64_t now = 0;
  void on_node(const RawNode& n) override {
    nodes.push_back(n);
    if (auto s = assembler.add(n, now)) scans.push_back(*s);
  }
  void on_health(const Health& h) override { healths.push_back(h); }
  void on_info(const DeviceInfo& i) override { infos.push_back(i); }
};

struct Rig {
  sim::LidarParams lidar;
  sim::World world = sim::parse_world_text("box 0 0 4 4\n");  // walls 2 m from the origin
  int64_t t = 1'000'000;  // before emu: it starts the head's clock
  sim::RplidarEmulator emu;
  Host host;
  explicit Rig(sim::RplidarEmulatorParams p = {}) : emu(make_lidar(), p, Pose2D{}, t) {}
  static sim::LidarParams make_lidar() {
    sim::LidarParams l;
    l.range_noise_std = 0.0;
    l.range_noise_fraction = 0.0;
    l.dropout_probability = 0.0;
    return l;
  }
  void send(Command c) {
    const auto b = encode_request(c);
    emu.receive(b.data(), b.size());
    pump();
  }
  void pump() {
    host.now = t;
    host.decoder.feed(emu.output().data(), emu.output().size(), host);
    emu.output().clear();
  }
  void run(double seconds) {  // 220 Hz steps, the robot standing still at the origin
    for (int64_t end = t + static_cast<int64_t>(seconds * 1e6); t < end;) {
      t += 4545;
      emu.advance(t, [](int64_t) { return Pose2D{}; }, world);
      pump();
    }
  }
};

}  // namespace

TEST(RplidarEmulator, AnswersHealthAndInfoAndStreamsOnlyWhileScanning) {
  Rig rig;
  rig.send(Command::kGetHealth);
  ASSERT_EQ(rig.host.healths.size(), 1u);
  EXPECT_EQ(rig.host.healths[0].status, HealthStatus::kGood);
  rig.send(Command::kGetInfo);
  ASSERT_EQ(rig.host.infos.size(), 1u);
  EXPECT_EQ(rig.host.infos[0].model, 0x18);
  rig.run(0.5);
  EXPECT_TRUE(rig.host.nodes.empty()) << "nodes before SCAN";
  rig.send(Command::kScan);
  rig.run(1.0);
  const std::size_t after_scan = rig.host.nodes.size();
  EXPECT_NEAR(static_cast<double>(after_scan), 2000.0, 20.0);  // one node per sample
  rig.send(Command::kStop);
  rig.run(0.5);
  EXPECT_EQ(rig.host.nodes.size(), after_scan);
  EXPECT_EQ(rig.host.decoder.stats().resync_bytes, 0u);
}

TEST(RplidarEmulator, HeadTurnsClockwiseAndTheScanSeesTheRoom) {
  Rig rig;
  rig.send(Command::kScan);
  rig.run(2.0);
  ASSERT_GE(rig.host.scans.size(), 12u);  // 7 Hz
  // Clockwise: the A1's angle grows from node to node within a revolution.
  int increasing = 0, total = 0;
  for (std::size_t i = 1; i < rig.host.nodes.size(); ++i) {
    if (rig.host.nodes[i].start) continue;
    ++total;
    increasing += rig.host.nodes[i].angle_q6 > rig.host.nodes[i - 1].angle_q6;
  }
  EXPECT_EQ(increasing, total);
  const auto& s = rig.host.scans[3];
  EXPECT_NEAR(s.num_ranges, 2000.0 / 7.0, 3.0);
  // Each ray measures the distance to the 4 m box from the lidar (mounted at the origin here).
  for (int i = 0; i < s.num_ranges; ++i) {
    const double th = s.thetas[static_cast<std::size_t>(i)];
    const double expect = 2.0 / std::max(std::abs(std::cos(th)), std::abs(std::sin(th)));
    ASSERT_NEAR(s.ranges[static_cast<std::size_t>(i)], expect, 0.01) << "theta " << th;
  }
  for (int i = 1; i < s.num_ranges; ++i) {
    EXPECT_LT(s.thetas[static_cast<std::size_t>(i)], s.thetas[static_cast<std::size_t>(i - 1)] + 1e-6);
    EXPECT_GE(s.times[static_cast<std::size_t>(i)], s.times[static_cast<std::size_t>(i - 1)]);
  }
}

TEST(RplidarEmulator, HealthErrorRefusesToScanAndResetPrintsABanner) {
  sim::RplidarEmulatorParams p;
  p.health = Health{HealthStatus::kError, 0x0042};
  Rig rig(p);
  rig.send(Command::kGetHealth);
  ASSERT_EQ(rig.host.healths.size(), 1u);
  EXPECT_EQ(rig.host.healths[0], p.health);
  rig.send(Command::kScan);
  rig.run(0.5);
  EXPECT_TRUE(rig.host.nodes.empty());
  rig.send(Command::kReset);
  EXPECT_GT(rig.host.decoder.stats().bytes_discarded, 20u);  // the banner is not a response
  EXPECT_EQ(rig.emu.stats().resets, 1u);
}
