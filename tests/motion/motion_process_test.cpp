// mbot_motion_controller and drive_square as processes on LCM (udpm, port 7762).
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <mbot_lcm_msgs/mbot_message_received_t.hpp>
#include <mbot_lcm_msgs/timestamp_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include "common/channels.hpp"
#include "common/conversions.hpp"
#include "common/lcm_bus.hpp"
#include "common/time.hpp"
#include "motion/paths.hpp"
#include "support/process_helpers.hpp"
#include "support/rate_figures.hpp"

using namespace botlab;
using botlab::testing::ChildProcess;
using botlab::testing::wait_for;

namespace {
const std::string kUrl = "udpm://239.255.76.67:7762?ttl=0";

bool file_contains(const std::string& path, const std::string& text) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str().find(text) != std::string::npos;
}
}

TEST(MotionProcess, ControllerContract) {
  LcmBus bus(kUrl);
  std::mutex m;
  std::vector<mbot_lcm_msgs::twist2D_t> cmds;
  std::vector<int64_t> cmd_times;
  std::vector<mbot_lcm_msgs::mbot_message_received_t> acks;
  bus.subscribe<mbot_lcm_msgs::twist2D_t>(channels::kVelCmd, [&](const mbot_lcm_msgs::twist2D_t& c) {
    std::lock_guard l(m);
    cmds.push_back(c);
    cmd_times.push_back(monotonic_us());
  });
  bus.subscribe<mbot_lcm_msgs::mbot_message_received_t>(channels::kMessageConfirm,
                                                        [&](const mbot_lcm_msgs::mbot_message_received_t& a) {
                                                          std::lock_guard l(m);
                                                          acks.push_back(a);
                                                        });
  std::atomic<bool> stop{false};
  std::thread t([&] {
    while (!stop) bus.handle_timeout(20);
  });
  const std::string log = ::testing::TempDir() + "motion_process_controller_" + std::to_string(::getpid()) + ".log";
  ChildProcess controller({std::string(BOTLAB_BIN_DIR) + "/mbot_motion_controller", "--lcm-url", kUrl, "--duration", "30"},
                          log);
  auto count = [&] { std::lock_guard l(m); return cmds.size(); };
  // The controller is up and subscribed (it says so) before the silence below means anything.
  ASSERT_TRUE(wait_for([&] { return file_contains(log, "waiting for MBOT_TIMESYNC"); }, 10.0))
      << "the controller did not start";

  // Odometry but no timesync yet: silence.
  for (int i = 0; i < 40; ++i) {
    bus.publish(channels::kOdometry, to_lcm(Pose2D{0, 0, 0}, now_utime()));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  bus.publish_raw(channels::kControllerPath, "garbage", 7);  // undecodable: counted, not fatal
  EXPECT_EQ(count(), 0u) << "commands before the first timesync";

  mbot_lcm_msgs::timestamp_t sync;
  sync.utime = now_utime();
  bus.publish(channels::kTimesync, sync);
  ASSERT_TRUE(wait_for([&] { return count() >= 30; }, 5.0));
  {
    std::lock_guard l(m);
    // The rate is a figure, asserted only as a benchmark (a loaded machine may be slow).
    const double secs = static_cast<double>(cmd_times.back() - cmd_times[cmd_times.size() - 21]) * 1e-6;
    std::printf("[ figures ] MBOT_VEL_CMD at %.1f Hz\n", 20.0 / secs);
    if (botlab::testing::assert_rates()) {
      EXPECT_GE(20.0 / secs, 20.0) << "MBOT_VEL_CMD rate";
    }
    EXPECT_EQ(cmds.back().vx, 0.0f) << "no path: zero command";
  }
  // A path: acknowledged with its creation time, then the robot is driven along it.
  const auto path = motion::to_path_message(motion::waypoint_path({0, 0, 0}, {{1.0, 0.0}}), now_utime());
  bus.publish(channels::kControllerPath, path);
  ASSERT_TRUE(wait_for([&] { std::lock_guard l(m); return !acks.empty(); }, 3.0));
  {
    std::lock_guard l(m);
    EXPECT_EQ(acks.front().creation_time, path.utime);
    EXPECT_EQ(acks.front().channel, channels::kControllerPath);
  }
  bus.publish(channels::kOdometry, to_lcm(Pose2D{0.1, 0, 0}, now_utime()));
  ASSERT_TRUE(wait_for([&] { std::lock_guard l(m); return !cmds.empty() && cmds.back().vx > 0.3f; }, 3.0));
  // An empty path stops it.
  bus.publish(channels::kControllerPath, motion::to_path_message({}, now_utime()));
  ASSERT_TRUE(wait_for([&] { std::lock_guard l(m); return acks.size() >= 2 && cmds.back().vx == 0.0f; }, 3.0));
  EXPECT_EQ(controller.stop(), 0);
  stop = true;
  t.join();
}

TEST(MotionProcess, DriveSquarePublishesUntilAcknowledgedThenWaitsForTheDrive) {
  LcmBus bus(kUrl);
  std::atomic<bool> stop{false};
  std::atomic<int> paths{0};
  bus.subscribe_raw(channels::kControllerPath, [&](const void*, int64_t) { ++paths; });
  std::thread t([&] {
    int64_t last = 0;
    while (!stop) {
      if (monotonic_us() - last > 20000) {
        bus.publish(channels::kOdometry, to_lcm(Pose2D{0.5, 0.25, 0.1}, now_utime()));
        mbot_lcm_msgs::timestamp_t sync;
        sync.utime = now_utime();
        bus.publish(channels::kTimesync, sync);
        last = monotonic_us();
      }
      bus.handle_timeout(5);
    }
  });
  {
    // No controller: no acknowledgement, drive_square gives up with an error.
    ChildProcess lonely({std::string(BOTLAB_BIN_DIR) + "/drive_square", "--lcm-url", kUrl, "--timeout", "1.5"});
    EXPECT_EQ(lonely.wait_exit(10.0), 1);
  }
  // With a controller the path is acknowledged; the robot (odometry) stands still, so the path is
  // never driven: the program keeps waiting (and says why when --finish-timeout runs out).
  ChildProcess controller({std::string(BOTLAB_BIN_DIR) + "/mbot_motion_controller", "--lcm-url", kUrl, "--duration", "30"});
  const std::string square_log = ::testing::TempDir() + "motion_process_square_" + std::to_string(::getpid()) + ".log";
  ChildProcess square({std::string(BOTLAB_BIN_DIR) + "/drive_square", "--lcm-url", kUrl, "--loops", "2", "--timeout", "10",
                       "--finish-timeout", "3"},
                      square_log);
  EXPECT_EQ(square.wait_exit(15.0), 1);
  EXPECT_TRUE(file_contains(square_log, "acknowledged"));
  EXPECT_TRUE(file_contains(square_log, "not driven within 3 s"));
  ChildProcess maze({std::string(BOTLAB_BIN_DIR) + "/drive_maze", "--lcm-url", kUrl, "--timeout", "10"});
  const int before = paths;
  ASSERT_TRUE(wait_for([&] { return paths > before; }, 10.0)) << "drive_maze sent no path";
  EXPECT_EQ(maze.stop(), 0);  // SIGTERM while it waits for the drive: a normal exit
  stop = true;
  t.join();
}
