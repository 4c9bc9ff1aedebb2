// Recovery in a live run (real time, as on the robot): mbot_sim + the real bridge on its pty,
// mbot_slam with a state directory, the motion controller and drive_square. While the robot
// drives, each process is killed with SIGKILL and started again:
// - mbot_slam: the new process resumes from its checkpoint, in the old frame (SLAM_POSE agrees
//   with TRUE_POSE, where a fresh start would be a metre off);
// - mbot_motion_controller: the wheels stop (the Pico's command timeout), and after the restart
//   drive_square sends the rest of the path again, so the robot drives on;
// - mbot_lcm_serial: the wheels stop (the Pico's timesync watchdog), and drive on after it is back.
// drive_square must finish the square. The recovery times are printed as figures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include "common/channels.hpp"
#include "common/lcm_bus.hpp"
#include "common/time.hpp"
#include "support/process_helpers.hpp"

using namespace botlab;
using botlab::testing::ChildProcess;
using botlab::testing::wait_for;

namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7941?ttl=0";

struct Watch {
  std::mutex m;
  std::deque<mbot_lcm_msgs::pose2D_t> truths;  // the last few seconds
  int64_t slam_poses = 0;
  int64_t last_slam_arrival = 0;  // monotonic µs
  mbot_lcm_msgs::pose2D_t last_slam{};
  std::vector<double> slam_errors;  // since the last clear: SLAM_POSE vs TRUE_POSE (m)

  /// The robot's speed over the last 0.3 s of TRUE_POSE (m/s), or -1 if unknown.
  double speed() {
    std::lock_guard l(m);
    if (truths.size() < 2) return -1.0;
    const auto& b = truths.back();
    for (auto it = truths.rbegin(); it != truths.rend(); ++it) {
      const double dt = static_cast<double>(b.utime - it->utime) * 1e-6;
      if (dt >= 0.3) return std::hypot(b.x - it->x, b.y - it->y) / dt;
    }
    return -1.0;
  }
  mbot_lcm_msgs::pose2D_t truth() {
    std::lock_guard l(m);
    return truths.empty() ? mbot_lcm_msgs::pose2D_t{} : truths.back();
  }
};

std::vector<std::string> slam_args(const std::string& bin, const std::string& state) {
  return {bin + "/mbot_slam", "--lcm-url", kUrl, "--state-dir", state, "--checkpoint-period", "1"};
}

double max_of(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, x);
  return m;
}

}  // namespace

TEST(Recovery, KilledProcessesComeBackAndTheRobotFinishesItsSquare) {
  const std::string bin = BOTLAB_BIN_DIR;
  const auto dir = std::filesystem::temp_directory_path() / ("botlab_recovery_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "state");
  // A 4 m x 3.5 m room around the square, with two boxes for SLAM to hold on to.
  std::ofstream(dir / "room.world") << "box 0.5 0.5 4 3.5\nbox -0.9 -0.6 0.4 0.4\nbox 2.0 1.5 0.3 0.6\n";
  const std::string pico = (dir / "mbot_lcm").string(), state = (dir / "state").string();

  LcmBus bus(kUrl);
  Watch w;
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kTruePose, [&](const mbot_lcm_msgs::pose2D_t& p) {
    std::lock_guard l(w.m);
    w.truths.push_back(p);
    if (w.truths.size() > 500) w.truths.pop_front();
  });
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kSlamPose, [&](const mbot_lcm_msgs::pose2D_t& p) {
    std::lock_guard l(w.m);
    ++w.slam_poses;
    w.last_slam_arrival = monotonic_us();
    w.last_slam = p;
    const mbot_lcm_msgs::pose2D_t* nearest = nullptr;
    for (const auto& t : w.truths) {
      if (!nearest || std::llabs(t.utime - p.utime) < std::llabs(nearest->utime - p.utime)) nearest = &t;
    }
    if (nearest && std::llabs(nearest->utime - p.utime) < 10000) {
      w.slam_errors.push_back(std::hypot(p.x - nearest->x, p.y - nearest->y));
    }
  });
  // Joined on every way out of the test (a failed ASSERT returns early).
  struct Pump {
    std::atomic<bool> stop{false};
    std::thread thread;
    ~Pump() {
      stop = true;
      if (thread.joinable()) thread.join();
    }
  } pump;
  pump.thread = std::thread([&] {
    while (!pump.stop) bus.handle_timeout(20);
  });

  {
    ChildProcess sim({bin + "/mbot_sim", "--lcm-url", kUrl, "--pty-link", pico, "--sim.world", (dir / "room.world").string(),
                      "--duration", "150"},
                     (dir / "sim.out").string());
    ASSERT_TRUE(wait_for([&] { return std::filesystem::exists(pico); }, 10.0));
    auto bridge = std::make_unique<ChildProcess>(std::vector<std::string>{bin + "/mbot_lcm_serial", "--lcm-url", kUrl, "--device", pico},
                                                 (dir / "bridge.out").string());
    auto slam = std::make_unique<ChildProcess>(slam_args(bin, state), (dir / "slam.out").string());
    auto controller = std::make_unique<ChildProcess>(
        std::vector<std::string>{bin + "/mbot_motion_controller", "--lcm-url", kUrl, "--duration", "150"},
        (dir / "controller.out").string());
    ASSERT_TRUE(wait_for([&] { std::lock_guard l(w.m); return w.slam_poses > 5; }, 15.0)) << "no SLAM_POSE";
    ChildProcess square({bin + "/drive_square", "--lcm-url", kUrl, "--loops", "2", "--timeout", "10"},
                        (dir / "square.out").string());

    // 1. SLAM, killed at the first corner: resumes from its checkpoint in the old frame.
    ASSERT_TRUE(wait_for([&] { return w.truth().x > 0.9; }, 20.0)) << "the robot did not drive";
    ASSERT_TRUE(wait_for([&] { return std::filesystem::exists(dir / "state" / "slam_checkpoint.txt"); }, 5.0));
    {
      std::lock_guard l(w.m);
      EXPECT_LT(max_of(w.slam_errors), 0.1) << "SLAM was off before the kill";
    }
    slam->signal(SIGKILL);
    slam->wait_exit(5.0);
    const mbot_lcm_msgs::pose2D_t at_kill = w.truth();
    const int64_t restarted = monotonic_us();
    slam = std::make_unique<ChildProcess>(slam_args(bin, state), (dir / "slam2.out").string());
    ASSERT_TRUE(wait_for([&] { std::lock_guard l(w.m); return w.last_slam_arrival > restarted; }, 15.0))
        << "no SLAM_POSE after the restart";
    double resume_s = 0.0;
    {
      std::lock_guard l(w.m);
      resume_s = static_cast<double>(w.last_slam_arrival - restarted) * 1e-6;
      w.slam_errors.clear();
    }
    // Two seconds of poses after the restart: in the old frame, where the robot really is.
    const int64_t resumed_poses = [&] { std::lock_guard l(w.m); return w.slam_poses; }();
    ASSERT_TRUE(wait_for([&] { std::lock_guard l(w.m); return w.slam_poses > resumed_poses + 10; }, 10.0));
    double resume_error = 0.0;
    {
      std::lock_guard l(w.m);
      ASSERT_FALSE(w.slam_errors.empty());
      resume_error = max_of(w.slam_errors);
    }
    // A fresh start would put SLAM_POSE at the origin, at_kill.x (> 0.9 m) away.
    EXPECT_LT(resume_error, 0.15) << "SLAM did not resume in the old frame";
    std::printf("[ figures ] mbot_slam kill -9 at (%.2f, %.2f): first SLAM_POSE %.2f s after the restart; "
                "worst SLAM error over the next 10 poses %.3f m (a fresh start would be %.2f m off)\n",
                at_kill.x, at_kill.y, resume_s, resume_error, std::hypot(at_kill.x, at_kill.y));
    std::fflush(stdout);  // before the next fork: a child must not inherit (and repeat) the buffer

    // 2. The controller: the wheels stop, and after the restart the robot drives on.
    ASSERT_TRUE(wait_for([&] { return w.speed() > 0.1; }, 10.0)) << "the robot is not driving";
    const int64_t controller_killed = monotonic_us();
    controller->signal(SIGKILL);
    controller->wait_exit(5.0);
    ASSERT_TRUE(wait_for([&] { const double v = w.speed(); return v >= 0.0 && v < 0.02; }, 10.0))
        << "the robot kept driving without its controller";
    // The Pico stops the wheels 0.5 s (command_timeout_s) after the last command, and the speed
    // needs 0.3 s to read "stopped": by now MBOT_VEL_CMD has been silent for longer than
    // drive_square's controller_lost_s (0.5 s), so it takes the next command for a new controller.
    const double controller_stop_s = static_cast<double>(monotonic_us() - controller_killed) * 1e-6;
    const int64_t controller_restarted = monotonic_us();
    controller = std::make_unique<ChildProcess>(
        std::vector<std::string>{bin + "/mbot_motion_controller", "--lcm-url", kUrl, "--duration", "150"},
        (dir / "controller2.out").string());
    ASSERT_TRUE(wait_for([&] { return w.speed() > 0.1; }, 15.0)) << "the robot did not drive on after the controller restart";
    const double controller_resume_s = static_cast<double>(monotonic_us() - controller_restarted) * 1e-6;
    std::printf("[ figures ] mbot_motion_controller kill -9: robot stopped (< 2 cm/s) %.2f s later; driving again "
                "%.2f s after the restart\n",
                controller_stop_s, controller_resume_s);
    std::fflush(stdout);  // before the next fork: a child must not inherit (and repeat) the buffer

    // 3. The bridge: the Pico's timesync watchdog stops the wheels; a new bridge brings them back.
    const int64_t bridge_killed = monotonic_us();
    bridge->signal(SIGKILL);
    bridge->wait_exit(5.0);
    ASSERT_TRUE(wait_for([&] { const double v = w.speed(); return v >= 0.0 && v < 0.02; }, 10.0))
        << "the wheels kept turning without the bridge";
    const double bridge_stop_s = static_cast<double>(monotonic_us() - bridge_killed) * 1e-6;
    const int64_t bridge_restarted = monotonic_us();
    bridge = std::make_unique<ChildProcess>(std::vector<std::string>{bin + "/mbot_lcm_serial", "--lcm-url", kUrl, "--device", pico},
                                            (dir / "bridge2.out").string());
    ASSERT_TRUE(wait_for([&] { return w.speed() > 0.1; }, 15.0)) << "the robot did not drive on after the bridge restart";
    const double bridge_resume_s = static_cast<double>(monotonic_us() - bridge_restarted) * 1e-6;
    std::printf("[ figures ] mbot_lcm_serial kill -9: wheels stopped (< 2 cm/s) %.2f s later; driving again %.2f s "
                "after the restart\n",
                bridge_stop_s, bridge_resume_s);
    std::fflush(stdout);  // before the next fork: a child must not inherit (and repeat) the buffer

    // The square is finished despite all of it, back at the start.
    EXPECT_EQ(square.wait_exit(90.0), 0) << "drive_square did not finish";
    const mbot_lcm_msgs::pose2D_t end = w.truth();
    EXPECT_LT(std::hypot(end.x, end.y), 0.15) << "not back at the start";
    controller->stop();
    slam->stop();
    bridge->stop();
    EXPECT_EQ(sim.stop(), 0);
  }
  pump.stop = true;
  pump.thread.join();
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
}
