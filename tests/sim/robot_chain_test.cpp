// The whole robot side in real time, as on the robot: mbot_sim (emulated Pico on a pty, LIDAR,
// TRUE_POSE) + the real mbot_lcm_serial bridge on that pty + mbot_motion_controller + drive_square.
// One loop of the 1 m square must come back to the start.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include "common/channels.hpp"
#include "common/lcm_bus.hpp"
#include "support/process_helpers.hpp"

using namespace botlab;
using botlab::testing::ChildProcess;
using botlab::testing::wait_for;

TEST(RobotChain, SimBridgeControllerDriveSquare) {
  const std::string bin = BOTLAB_BIN_DIR;
  if (!std::filesystem::exists(bin + "/mbot_lcm_serial")) GTEST_SKIP() << "mbot_lcm_serial not built";
  const std::string url = "udpm://239.255.76.67:7763?ttl=0";
  const auto dir = std::filesystem::temp_directory_path() / ("botlab_chain_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string link = (dir / "mbot_lcm").string();

  LcmBus bus(url);
  std::mutex m;
  std::map<std::string, int64_t> counts;
  mbot_lcm_msgs::pose2D_t truth{};
  double max_x = -1e9, max_y = -1e9;
  for (const char* ch : {channels::kOdometry, channels::kTruePose}) {
    bus.subscribe<mbot_lcm_msgs::pose2D_t>(ch, [&, ch](const mbot_lcm_msgs::pose2D_t& p) {
      std::lock_guard l(m);
      ++counts[ch];
      if (std::string(ch) == channels::kTruePose) {
        truth = p;
        max_x = std::max(max_x, static_cast<double>(p.x));
        max_y = std::max(max_y, static_cast<double>(p.y));
      }
    });
  }
  for (const char* ch : {channels::kLidar, channels::kImu, channels::kEncoders, channels::kVel, channels::kVelCmd}) {
    bus.subscribe_raw(ch, [&, ch](const void*, int64_t) {
      std::lock_guard l(m);
      ++counts[ch];
    });
  }
  std::atomic<bool> stop{false};
  std::thread t([&] {
    while (!stop) bus.handle_timeout(20);
  });

  const std::string world = std::string(BOTLAB_DATA_DIR) + "/botlab_maps/drive_square_10mx10m_5cm.map";
  ChildProcess sim({bin + "/mbot_sim", "--lcm-url", url, "--pty-link", link, "--sim.world", world, "--duration", "60"},
                   (dir / "sim.out").string());
  ASSERT_TRUE(wait_for([&] { return std::filesystem::exists(link); }, 10.0));
  ChildProcess bridge({bin + "/mbot_lcm_serial", "--lcm-url", url, "--device", link}, (dir / "bridge.out").string());
  ChildProcess controller({bin + "/mbot_motion_controller", "--lcm-url", url, "--duration", "60"});
  ASSERT_TRUE(wait_for([&] { std::lock_guard l(m); return counts[channels::kOdometry] > 100; }, 10.0))
      << "no odometry through the bridge";
  ChildProcess square({bin + "/drive_square", "--lcm-url", url, "--loops", "1", "--timeout", "10"});
  // drive_square exits 0 once the robot has driven the loop (about 11 s at 0.4 m/s).
  EXPECT_EQ(square.wait_exit(45.0), 0) << "square not driven";
  // One loop: out to about (1, 1) and back to the start, judged from TRUE_POSE.
  EXPECT_TRUE(wait_for(
      [&] {
        std::lock_guard l(m);
        return max_x > 0.8 && max_y > 0.8 && std::hypot(truth.x, truth.y) < 0.1;
      },
      25.0));
  {
    std::lock_guard l(m);
    EXPECT_GT(max_x, 0.85);
    EXPECT_LT(max_x, 1.2);
    for (const char* ch : {channels::kLidar, channels::kImu, channels::kEncoders, channels::kVel, channels::kVelCmd,
                           channels::kTruePose}) {
      EXPECT_GT(counts[ch], 10) << ch;
    }
  }
  EXPECT_EQ(controller.stop(), 0);
  bridge.stop();
  EXPECT_EQ(sim.stop(), 0);
  stop = true;
  t.join();
  std::filesystem::remove_all(dir);
}
