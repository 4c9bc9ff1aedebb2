// The real-time simulator over its pseudo-terminal, with this test as the host: nothing before
// the first timesync, then telemetry frames at the control rate, commands drive the robot, and
// LIDAR / TRUE_POSE arrive on LCM.
#include <fcntl.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "common/channels.hpp"
#include "common/lcm_bus.hpp"
#include "common/time.hpp"
#include "firmware/protocol/frame.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/topics.hpp"
#include "support/process_helpers.hpp"
#include "support/rate_figures.hpp"

using namespace botlab;
using botlab::testing::ChildProcess;
using botlab::testing::wait_for;

namespace {
const std::string kUrl = "udpm://239.255.76.67:7761?ttl=0";

struct Host {
  int fd = -1;
  protocol::FrameDecoder decoder;
  int64_t frames = 0, odometry_frames = 0;
  mbot_lcm_msgs::pose2D_t odometry{};
  void poll() {
    uint8_t buf[4096];
    for (;;) {
      const ssize_t n = read(fd, buf, sizeof buf);
      if (n <= 0) break;
      decoder.feed(buf, static_cast<size_t>(n), [this](const protocol::Frame& f) {
        ++frames;
        if (f.topic == protocol::kTopicOdometry && protocol::unpack(f.payload, f.length, odometry)) ++odometry_frames;
      });
    }
  }
  template <class Msg>
  void send(uint16_t topic, const Msg& msg) {
    uint8_t frame[64];
    const size_t n = protocol::encode_message_frame(topic, msg, frame, sizeof frame);
    ASSERT_EQ(write(fd, frame, n), static_cast<ssize_t>(n));
  }
};
}  // namespace

TEST(RealtimeSim, EmulatedPicoOnPtyAndLidarOnLcm) {
  const auto dir = std::filesystem::temp_directory_path() / ("botlab_rt_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string world = (dir / "room.world").string();
  std::ofstream(world) << "box 0 0 4 4\n";
  const std::string link = (dir / "mbot_lcm").string();

  LcmBus bus(kUrl);
  std::mutex mutex;
  int64_t scans = 0, true_poses = 0;
  mbot_lcm_msgs::pose2D_t last_truth{};
  bus.subscribe<mbot_lcm_msgs::lidar_t>(channels::kLidar, [&](const mbot_lcm_msgs::lidar_t& s) {
    std::lock_guard lock(mutex);
    if (s.num_ranges > 200) ++scans;
  });
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kTruePose, [&](const mbot_lcm_msgs::pose2D_t& p) {
    std::lock_guard lock(mutex);
    ++true_poses;
    last_truth = p;
  });
  std::atomic<bool> stop{false};
  std::thread lcm_thread([&] {
    while (!stop) bus.handle_timeout(20);
  });

  ChildProcess sim({std::string(BOTLAB_BIN_DIR) + "/mbot_sim", "--lcm-url", kUrl, "--pty-link", link, "--sim.world",
                    world, "--duration", "30"},
                   (dir / "sim.out").string());
  ASSERT_TRUE(wait_for([&] { return std::filesystem::exists(link); }, 10.0)) << "no pty link";
  Host host;
  host.fd = open(link.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(host.fd, 0);
  termios tio{};
  tcgetattr(host.fd, &tio);
  cfmakeraw(&tio);
  tcsetattr(host.fd, TCSANOW, &tio);

  // Lidar and ground truth flow from the start; the Pico stays silent until a timesync.
  EXPECT_TRUE(wait_for([&] { std::lock_guard l(mutex); return scans >= 3 && true_poses >= 30; }, 5.0));
  host.poll();
  const int64_t before = host.frames;
  EXPECT_FALSE(wait_for([&] { host.poll(); return host.frames > before; }, 0.5)) << "telemetry before timesync";

  mbot_lcm_msgs::timestamp_t sync;
  sync.utime = now_utime();
  host.send(protocol::kTopicTimesync, sync);
  ASSERT_TRUE(wait_for([&] { host.poll(); return host.odometry_frames > 10; }, 3.0));
  // Drive forward at 0.2 m/s for 1.5 s (commands at 20 Hz, timesync every second).
  const int64_t t_start = monotonic_us();
  const int64_t frames_at_start = host.frames;
  int64_t last_sync = monotonic_us();
  while (monotonic_us() - t_start < 1500000) {
    if (monotonic_us() - last_sync > 900000) {
      sync.utime = now_utime();
      host.send(protocol::kTopicTimesync, sync);
      last_sync = monotonic_us();
    }
    mbot_lcm_msgs::twist2D_t cmd{};
    cmd.utime = now_utime();
    cmd.vx = 0.2f;
    host.send(protocol::kTopicVelCmd, cmd);
    wait_for([&] { host.poll(); return false; }, 0.05);
  }
  const double seconds = static_cast<double>(monotonic_us() - t_start) * 1e-6;
  // 7 frames per control tick at 220 Hz (allow for scheduling jitter): asserted as a benchmark.
  const double frame_rate = static_cast<double>(host.frames - frames_at_start) / seconds;
  std::printf("[ figures ] %.0f telemetry frames/s (7 per tick at 220 Hz: 1540)\n", frame_rate);
  EXPECT_GT(host.frames, frames_at_start);
  if (botlab::testing::assert_rates()) {
    EXPECT_GT(frame_rate, 0.8 * 7 * 220);
  }
  EXPECT_GT(host.odometry.x, 0.15);
  EXPECT_LT(host.odometry.x, 0.4);
  {
    std::lock_guard l(mutex);
    EXPECT_GT(last_truth.x, 0.15);
    EXPECT_NEAR(last_truth.x, host.odometry.x, 0.05);
  }
  close(host.fd);
  EXPECT_EQ(sim.stop(), 0);
  stop = true;
  lcm_thread.join();
  std::filesystem::remove_all(dir);
}
