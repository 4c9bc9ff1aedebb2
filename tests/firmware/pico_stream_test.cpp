// The emulated Pico's stream pump: host bytes read after the tick, a bounded output queue, garbage
// at its rate.
#include "firmware/emu/pico_stream.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "firmware/protocol/frame.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/topics.hpp"

using namespace botlab;
using namespace botlab::firmware;

namespace {

EmulatedPico make_pico() {
  return EmulatedPico(FirmwareParams{}, Geometry{}, table2_calibration(), plant::PlantParams{}, 3);
}

std::vector<uint8_t> timesync_frame(int64_t utime) {
  mbot_lcm_msgs::timestamp_t ts;
  ts.utime = utime;
  std::vector<uint8_t> out(protocol::kMaxFrameBytes);
  out.resize(protocol::encode_message_frame(protocol::kTopicTimesync, ts, out.data(), out.size()));
  return out;
}

/// A host that hands over `pending` once and keeps everything written to it.
struct Host {
  std::vector<uint8_t> pending, received;
  bool accepts = true;
  PicoStream::Read read() {
    return [this](uint8_t* data, std::size_t n) -> long {
      const std::size_t k = std::min(n, pending.size());
      if (k == 0) return 0;
      std::memcpy(data, pending.data(), k);
      pending.erase(pending.begin(), pending.begin() + static_cast<long>(k));
      return static_cast<long>(k);
    };
  }
  PicoStream::Write write() {
    return [this](const uint8_t* data, std::size_t n) -> long {
      if (!accepts) return 0;
      received.insert(received.end(), data, data + n);
      return static_cast<long>(n);
    };
  }
};

int64_t last_odometry_utime(const std::vector<uint8_t>& bytes) {
  int64_t utime = -1;
  protocol::FrameDecoder decoder;
  decoder.feed(bytes.data(), bytes.size(), [&](const protocol::Frame& f) {
    mbot_lcm_msgs::pose2D_t odo;
    if (f.topic == protocol::kTopicOdometry && protocol::unpack(f.payload, f.length, odo)) utime = odo.utime;
  });
  return utime;
}

}  // namespace

TEST(PicoStream, HostBytesAreReadAfterTheTickSoTheTimesyncMeetsTheClockOfTheirArrival) {
  EmulatedPico pico = make_pico();
  PicoStream stream(pico, 0.0, 1);
  Host host;
  stream.period(0.010, host.read(), host.write());  // no timesync yet: the board is silent
  EXPECT_TRUE(host.received.empty());
  constexpr int64_t kHostTime = 1'700'000'000'000'000;
  host.pending = timesync_frame(kHostTime);
  stream.period(0.010, host.read(), host.write());  // the timesync arrives during this period
  host.received.clear();
  stream.period(0.004, host.read(), host.write());
  // Read after the 10 ms tick, the timesync pairs the host's time with the clock at its arrival;
  // the next tick, 4 ms later, is stamped 4 ms after it (read before that tick it would be 14 ms).
  EXPECT_EQ(last_odometry_utime(host.received), kHostTime + 4000);
  EXPECT_EQ(stream.counters().bytes_in, timesync_frame(kHostTime).size());
}

TEST(PicoStream, AHostThatStopsReadingFillsABoundedQueueAndBurstsAreDropped) {
  EmulatedPico pico = make_pico();
  PicoStream stream(pico, 0.0, 1);
  Host host;
  host.pending = timesync_frame(1'700'000'000'000'000);
  host.accepts = false;
  for (int i = 0; i < 2000; ++i) stream.period(1.0 / 220.0, host.read(), host.write());
  EXPECT_LE(stream.queued(), PicoStream::kMaxQueued);
  EXPECT_GT(stream.counters().bursts_dropped, 0u);
  EXPECT_EQ(stream.counters().bytes_out, 0u);
  host.accepts = true;
  stream.period(1.0 / 220.0, host.read(), host.write());
  EXPECT_EQ(stream.queued(), 0u);
  EXPECT_GT(host.received.size(), PicoStream::kMaxQueued / 2);
}

TEST(PicoStream, GarbageComesAtItsRate) {
  EmulatedPico pico = make_pico();
  PicoStream stream(pico, 500.0, 9);
  Host host;
  host.pending = timesync_frame(1'700'000'000'000'000);
  for (int i = 0; i < 220; ++i) stream.period(1.0 / 220.0, host.read(), host.write());
  // One second at 500 bytes/s (the first period, before the timesync, sends nothing).
  EXPECT_NEAR(static_cast<double>(stream.counters().garbage_injected), 500.0 * 219.0 / 220.0, 2.0);
  EXPECT_NE(stream.counters_line(0).find("garbage_injected="), std::string::npos);
}
