// End to end in real time, as on the robot: mbot_sim with the RPLidar A1 emulated on a pty, the
// real rplidar_driver on it, mbot_lcm_serial on the Pico's pty, mbot_slam, the motion controller
// and one loop of drive_square. LIDAR must arrive at the A1's rate with plausible ranges, and
// SLAM's pose error against TRUE_POSE must be as good as with the simulator's LIDAR-over-LCM
// shortcut, run the same way right after.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "common/channels.hpp"
#include "common/lcm_bus.hpp"
#include "support/process_helpers.hpp"

using namespace botlab;
using botlab::testing::ChildProcess;
using botlab::testing::wait_for;

namespace {

struct RunResult {
  int scans = 0;
  double scan_seconds = 0.0;
  int min_rays = 1 << 30, max_rays = 0;
  double median_range = 0.0;
  double max_x = -1e9, max_y = -1e9;  // how far the robot really went
  std::vector<double> errors;  // SLAM_POSE vs TRUE_POSE at the same time (m)
  double mean_error() const {
    double s = 0.0;
    for (double e : errors) s += e;
    return errors.empty() ? 1e9 : s / static_cast<double>(errors.size());
  }
  double max_error() const { return errors.empty() ? 1e9 : *std::max_element(errors.begin(), errors.end()); }
};

RunResult run_chain(bool lidar_pty, const std::string& url, const std::filesystem::path& dir) {
  const std::string bin = BOTLAB_BIN_DIR;
  const std::string tag = lidar_pty ? "pty" : "lcm";
  const std::string world = (dir / "room.world").string();
  const std::string pico = (dir / ("mbot_lcm_" + tag)).string(), lidar = (dir / ("rplidar_" + tag)).string();
  RunResult r;
  LcmBus bus(url);
  std::mutex m;
  std::deque<mbot_lcm_msgs::pose2D_t> truths;
  std::vector<float> ranges;
  int64_t first_scan = 0, last_scan = 0;
  bus.subscribe<mbot_lcm_msgs::lidar_t>(channels::kLidar, [&](const mbot_lcm_msgs::lidar_t& s) {
    std::lock_guard l(m);
    ++r.scans;
    if (first_scan == 0) first_scan = s.utime;
    last_scan = s.utime;
    r.min_rays = std::min(r.min_rays, s.num_ranges);
    r.max_rays = std::max(r.max_rays, s.num_ranges);
    for (float x : s.ranges) {
      if (x > 0.0f) ranges.push_back(x);
    }
  });
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kTruePose, [&](const mbot_lcm_msgs::pose2D_t& p) {
    std::lock_guard l(m);
    truths.push_back(p);
    r.max_x = std::max(r.max_x, static_cast<double>(p.x));
    r.max_y = std::max(r.max_y, static_cast<double>(p.y));
    if (truths.size() > 2000) truths.pop_front();
  });
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kSlamPose, [&](const mbot_lcm_msgs::pose2D_t& p) {
    std::lock_guard l(m);
    // TRUE_POSE comes at 100 Hz: the nearest one is within 5 ms of the estimate's time.
    const auto it = std::min_element(truths.begin(), truths.end(), [&](const auto& a, const auto& b) {
      return std::llabs(a.utime - p.utime) < std::llabs(b.utime - p.utime);
    });
    if (it != truths.end() && std::llabs(it->utime - p.utime) < 10000) r.errors.push_back(std::hypot(p.x - it->x, p.y - it->y));
  });
  std::atomic<bool> stop{false};
  std::thread t([&] {
    while (!stop) bus.handle_timeout(20);
  });
  {
    std::vector<std::string> sim_args = {bin + "/mbot_sim", "--lcm-url", url, "--pty-link", pico, "--sim.world", world,
                                         "--duration", "40"};
    if (lidar_pty) sim_args.insert(sim_args.end(), {"--lidar-pty", lidar});
    ChildProcess sim(sim_args, (dir / ("sim_" + tag + ".out")).string());
    EXPECT_TRUE(wait_for([&] { return std::filesystem::exists(pico) && (!lidar_pty || std::filesystem::exists(lidar)); }, 10.0));
    ChildProcess bridge({bin + "/mbot_lcm_serial", "--lcm-url", url, "--device", pico}, (dir / ("bridge_" + tag + ".out")).string());
    std::optional<ChildProcess> driver;
    if (lidar_pty) {
      driver.emplace(std::vector<std::string>{bin + "/rplidar_driver", "--lcm-url", url, "--device", lidar},
                     (dir / "driver.out").string());
    }
    ChildProcess slam({bin + "/mbot_slam", "--lcm-url", url}, (dir / ("slam_" + tag + ".out")).string());
    ChildProcess controller({bin + "/mbot_motion_controller", "--lcm-url", url, "--duration", "40"});
    EXPECT_TRUE(wait_for([&] { std::lock_guard l(m); return r.scans >= 5 && !r.errors.empty(); }, 10.0))
        << tag << ": no LIDAR or no SLAM_POSE";
    ChildProcess square({bin + "/drive_square", "--lcm-url", url, "--loops", "1", "--timeout", "10"});
    // drive_square exits 0 once the robot has driven the loop of the 1 m square (about 11 s).
    EXPECT_EQ(square.wait_exit(45.0), 0) << tag << ": square not driven";
    // Enough revolutions for the rate figure (over 10 s at 7 Hz), standing still at the end.
    EXPECT_TRUE(wait_for([&] { std::lock_guard l(m); return r.scans >= 90; }, 20.0)) << tag << ": LIDAR stopped";
    controller.stop();
    slam.stop();
    if (driver) {
      EXPECT_EQ(driver->stop(), 0);
    }
    bridge.stop();
    EXPECT_EQ(sim.stop(), 0);
  }
  stop = true;
  t.join();
  std::lock_guard l(m);
  r.scan_seconds = static_cast<double>(last_scan - first_scan) * 1e-6;
  if (!ranges.empty()) {
    std::nth_element(ranges.begin(), ranges.begin() + static_cast<long>(ranges.size() / 2), ranges.end());
    r.median_range = ranges[ranges.size() / 2];
  }
  return r;
}

}  // namespace

TEST(RplidarEndToEnd, DriverOnTheSimulatedA1FeedsSlamAsWellAsTheLcmShortcut) {
  const std::string bin = BOTLAB_BIN_DIR;
  for (const char* p : {"mbot_sim", "rplidar_driver", "mbot_lcm_serial", "mbot_slam", "mbot_motion_controller", "drive_square"}) {
    ASSERT_TRUE(std::filesystem::exists(bin + "/" + p)) << p << " not built";
  }
  const auto dir = std::filesystem::temp_directory_path() / ("botlab_rplidar_e2e_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  // A 4 m x 3.5 m room around the square, with two boxes for SLAM to hold on to.
  std::ofstream(dir / "room.world") << "box 0.5 0.5 4 3.5\nbox -0.9 -0.6 0.4 0.4\nbox 2.0 1.5 0.3 0.6\n";

  const RunResult pty = run_chain(true, "udpm://239.255.76.67:8010?ttl=0", dir);
  const RunResult lcm = run_chain(false, "udpm://239.255.76.67:8011?ttl=0", dir);
  std::printf("LIDAR over the pty: %d scans in %.1f s, %d..%d rays, median range %.2f m; SLAM error mean %.3f max %.3f m (%zu poses)\n",
              pty.scans, pty.scan_seconds, pty.min_rays, pty.max_rays, pty.median_range, pty.mean_error(),
              pty.max_error(), pty.errors.size());
  std::printf("LIDAR over LCM:     %d scans in %.1f s, %d..%d rays, median range %.2f m; SLAM error mean %.3f max %.3f m (%zu poses)\n",
              lcm.scans, lcm.scan_seconds, lcm.min_rays, lcm.max_rays, lcm.median_range, lcm.mean_error(),
              lcm.max_error(), lcm.errors.size());

  // The A1 at 7 Hz, 2000 samples/s: one message per revolution of about 285 rays.
  ASSERT_GT(pty.scan_seconds, 10.0);
  EXPECT_NEAR(pty.scans / pty.scan_seconds, 7.0, 0.7);
  EXPECT_GE(pty.min_rays, 250);
  EXPECT_LE(pty.max_rays, 320);
  EXPECT_NEAR(pty.median_range, lcm.median_range, 0.2);
  EXPECT_GT(pty.median_range, 0.5);
  EXPECT_LT(pty.median_range, 3.0);
  // SLAM on the driver's LIDAR is as accurate as on the shortcut's.
  for (const RunResult* run : {&pty, &lcm}) {
    EXPECT_GT(run->max_x, 0.8) << "the robot did not drive the square";
    EXPECT_GT(run->max_y, 0.8) << "the robot did not drive the square";
    ASSERT_GT(run->errors.size(), 60u);  // SLAM_POSE once per scan
  }
  EXPECT_LT(pty.mean_error(), std::max(1.5 * lcm.mean_error(), lcm.mean_error() + 0.02));
  EXPECT_LT(pty.max_error(), std::max(1.5 * lcm.max_error(), lcm.max_error() + 0.05));
  EXPECT_LT(pty.mean_error(), 0.05);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
}
