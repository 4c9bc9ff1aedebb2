// The RPLidar response decoder on hostile input: random bytes, random mutations of a real
// stream. It never crashes or over-reads (run under ASan/UBSan in CI), every byte is accounted
// for, and a good stream after garbage is recovered.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "rplidar/assembler.hpp"
#include "rplidar/decoder.hpp"

using namespace botlab::rplidar;

namespace {

struct Count : ResponseListener {
  uint64_t nodes = 0, infos = 0, healths = 0, scans = 0;
  RevolutionAssembler* assembler = nullptr;
  int64_t t = 0;
  uint64_t revolutions = 0;
  void on_node(const RawNode& n) override {
    ++nodes;
    if (assembler && assembler->add(n, t += 500)) ++revolutions;
  }
  void on_info(const DeviceInfo&) override { ++infos; }
  void on_health(const Health&) override { ++healths; }
  void on_scan_started() override { ++scans; }
};

std::vector<uint8_t> good_stream(int nodes, std::mt19937& rng) {
  std::vector<uint8_t> out;
  const auto d = encode_descriptor(scan_descriptor());
  out.insert(out.end(), d.begin(), d.end());
  for (int i = 0; i < nodes; ++i) {
    const auto b = encode_node(RawNode{i % 300 == 0, static_cast<uint8_t>(rng() % 64),
                                       static_cast<uint16_t>((i % 300) * kMaxAngleQ6 / 300),
                                       static_cast<uint16_t>(rng() % 20000)});
    out.insert(out.end(), b.begin(), b.end());
  }
  return out;
}

}  // namespace

TEST(RplidarFuzz, RandomBytesNeverCrashAndAreAllAccountedFor) {
  std::mt19937 rng(1234);
  for (int round = 0; round < 20; ++round) {
    std::vector<uint8_t> bytes(20000);
    for (auto& b : bytes) b = static_cast<uint8_t>(rng());
    if (round % 2 == 1) {  // sprinkle syncs and descriptors so every state is reached
      for (int k = 0; k < 50; ++k) {
        const auto d = encode_descriptor(k % 3 == 0 ? scan_descriptor() : k % 3 == 1 ? info_descriptor() : health_descriptor());
        const std::size_t at = rng() % (bytes.size() - d.size());
        std::copy(d.begin(), d.end(), bytes.begin() + static_cast<long>(at));
      }
    }
    ResponseDecoder d;
    RplidarParams p;
    p.min_nodes = 1;
    RevolutionAssembler a(p);
    Count c;
    c.assembler = &a;
    std::size_t i = 0;
    while (i < bytes.size()) {
      const std::size_t n = std::min<std::size_t>(1 + rng() % 300, bytes.size() - i);
      d.feed(bytes.data() + i, n, c);
      i += n;
    }
    const ResponseStats& s = d.stats();
    EXPECT_EQ(c.nodes, s.nodes);
    EXPECT_EQ(c.infos, s.infos);
    EXPECT_EQ(c.healths, s.healths);
    // Every byte is in a decoded item, counted as dropped, or still buffered (< one response).
    const uint64_t used = s.nodes * kNodeBytes + s.infos * kInfoBytes + s.healths * kHealthBytes +
                          (s.descriptors + s.unknown_descriptors) * kDescriptorBytes + s.bytes_discarded + s.resync_bytes;
    EXPECT_LE(used, bytes.size() + 256);  // an unknown descriptor's skipped length may run past the end
    EXPECT_GE(used + kInfoBytes + kDescriptorBytes, bytes.size());
  }
}

TEST(RplidarFuzz, MutatedStreamLosesOnlyNodesNearTheDamage) {
  std::mt19937 rng(99);
  for (int round = 0; round < 10; ++round) {
    std::vector<uint8_t> bytes = good_stream(6000, rng);
    const int flips = 20;
    for (int k = 0; k < flips; ++k) bytes[7 + rng() % (bytes.size() - 7)] ^= static_cast<uint8_t>(1 + rng() % 255);
    ResponseDecoder d;
    Count c;
    d.feed(bytes.data(), bytes.size(), c);
    // A damaged byte costs at most a handful of nodes while the decoder finds the grid again.
    EXPECT_GE(c.nodes, 6000u - 5u * flips);
    EXPECT_LE(c.nodes, 6000u + 2u);
  }
}

TEST(RplidarFuzz, GoodStreamAfterGarbageIsRecovered) {
  std::mt19937 rng(5);
  std::vector<uint8_t> bytes(5000);
  for (auto& b : bytes) b = static_cast<uint8_t>(rng());
  const std::vector<uint8_t> good = good_stream(3000, rng);
  bytes.insert(bytes.end(), good.begin(), good.end());
  ResponseDecoder d;
  RplidarParams p;
  RevolutionAssembler a(p);
  Count c;
  c.assembler = &a;
  d.feed(bytes.data(), bytes.size(), c);
  EXPECT_GE(c.scans, 1u);
  EXPECT_GE(c.revolutions, 8u);  // 10 revolutions of 300 nodes; the first and last are partial
  EXPECT_GT(d.stats().bytes_discarded + d.stats().resync_bytes, 0u);
}
