// The faults against the running programs: a .map path that is a device or a FIFO makes every
// loader fail at once (no hang, no memory growth); a clock jump in MBOT_ODOMETRY does not stop
// SLAM_POSE and SLAM_STATUS reports it; the planner does not echo a hostile pose or goal.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/mbot_slam_reset_t.hpp>
#include <mbot_lcm_msgs/path2D_t.hpp>
#include <mbot_lcm_msgs/planner_request_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/slam_status_t.hpp>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <functional>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/channels.hpp"
#include "common/time.hpp"
#include "faults/fault_helpers.hpp"
#include "support/process_helpers.hpp"

using namespace botlab;
namespace fs = std::filesystem;
namespace m = mbot_lcm_msgs;

using botlab::testing::ChildProcess;

namespace {

const std::string kBin = BOTLAB_BIN_DIR;

// A refusal is an error exit: not still running (-2), not a crash (128 + the signal).
void expect_refused(int status, const char* what) {
  EXPECT_GT(status, 0) << what;
  EXPECT_LT(status, 128) << what << ": killed by a signal";
}

fs::path special_files_dir() {
  const fs::path dir = fs::temp_directory_path() / ("botlab_special_maps_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  if (!fs::exists(dir / "zero.map")) fs::create_symlink("/dev/zero", dir / "zero.map");
  if (!fs::exists(dir / "urandom.map")) fs::create_symlink("/dev/urandom", dir / "urandom.map");
  if (!fs::exists(dir / "fifo.map")) ::mkfifo((dir / "fifo.map").c_str(), 0600);
  return dir;
}

m::pose2D_t pose(double x, double y, int64_t utime) {
  m::pose2D_t p{};
  p.utime = utime;
  p.x = static_cast<float>(x);
  p.y = static_cast<float>(y);
  return p;
}

m::lidar_t scan_at(int64_t end) {
  // A 2 m square room seen from its centre.
  m::lidar_t s{};
  s.utime = end;
  s.num_ranges = 180;
  for (int i = 0; i < 180; ++i) {
    const double a = i * 2.0 * M_PI / 180.0;
    const double r = 1.0 / std::max(std::abs(std::cos(a)), std::abs(std::sin(a)));
    s.ranges.push_back(static_cast<float>(r));
    s.thetas.push_back(static_cast<float>(a));
    s.times.push_back(end - (179 - i) * 700);
    s.intensities.push_back(1.0f);
  }
  return s;
}

}  // namespace

TEST(SpecialMapFiles, EveryLoaderRefusesDevicesAndFifosAtOnce) {
  const fs::path dir = special_files_dir();
  const std::string repo = BOTLAB_REPO_DIR;
  const std::string estimate = (dir / "estimate.tum").string();
  std::ofstream(estimate) << "0 0 0 0 0 0 0 1\n";
  for (const char* name : {"zero.map", "urandom.map", "fifo.map"}) {
    const std::string f = (dir / name).string();
    SCOPED_TRACE(f);
    {
      ChildProcess slam({kBin + "/mbot_slam", "--lcm-url", "memq://", "--localization-only", "--map", f});
      expect_refused(slam.wait_exit(10.0), "mbot_slam --map");
    }
    {
      ChildProcess eval({kBin + "/slam_eval", "--estimate", estimate, "--map", repo + "/logs/drive_square.map",
                  "--truth-map", f});
      expect_refused(eval.wait_exit(20.0), "slam_eval --truth-map");
    }
    {
      ChildProcess sim({kBin + "/sim_offline", "--out", (dir / "out.log").string(), "--sim.world", f, "--duration", "1"});
      expect_refused(sim.wait_exit(10.0), "sim_offline --sim.world");
    }
  }
  // astar_test reads <name>.map from its data directory.
  const fs::path data = dir / "astar";
  fs::create_directories(data);
  if (!fs::exists(data / "convex.map")) ::mkfifo((data / "convex.map").c_str(), 0600);
  ChildProcess astar({kBin + "/astar_test", "--data-dir", data.string(), "--only", "convex"});
  expect_refused(astar.wait_exit(10.0), "astar_test on a FIFO (-2: it hangs)");
}

TEST(SpecialMapFiles, SystemResetWithADeviceMapIsRefusedAndSlamGoesOn) {
  const fs::path dir = special_files_dir();
  const std::string url = faults::udpm_url(7930);
  LcmBus bus(url);
  std::atomic<int> statuses{0};
  bus.subscribe_raw(channels::kSlamStatus, [&](const void*, int64_t) { ++statuses; });
  ChildProcess slam({kBin + "/mbot_slam", "--lcm-url", url, "--num-particles", "20"});
  ASSERT_TRUE(faults::spin_until(bus, 10.0, [&] { return statuses > 0; }));
  for (const char* name : {"urandom.map", "fifo.map", "zero.map"}) {
    m::mbot_slam_reset_t r{};
    r.utime = now_utime();
    r.slam_mode = 2;
    r.slam_map_location = (dir / name).string();
    bus.publish(channels::kSystemReset, r);
  }
  const int before = statuses;
  EXPECT_TRUE(faults::spin_until(bus, 5.0, [&] { return statuses > before + 1; })) << "mbot_slam stopped responding";
  EXPECT_EQ(slam.stop(), 0);
}

TEST(ClockJumpLive, OneFarFutureOdometryDoesNotStopSlamPose) {
  const std::string url = faults::udpm_url(7931);
  LcmBus bus(url);
  std::mutex mu;
  std::vector<int64_t> pose_stamps;
  std::string last_status;
  bus.subscribe<m::pose2D_t>(channels::kSlamPose, [&](const m::pose2D_t& p) {
    std::lock_guard l(mu);
    pose_stamps.push_back(p.utime);
  });
  bus.subscribe<m::slam_status_t>(channels::kSlamStatus, [&](const m::slam_status_t& s) {
    std::lock_guard l(mu);
    last_status = s.map_path;
  });
  ChildProcess slam({kBin + "/mbot_slam", "--lcm-url", url, "--num-particles", "50", "--mapping.width_m", "6",
              "--mapping.height_m", "6", "--mapping.origin_x", "-3", "--mapping.origin_y", "-3"});
  int64_t t = now_utime();
  int64_t next_scan = t + 140'000;
  // Odometry at 50 Hz and a scan every 140 ms, stamped like a live robot (standing still).
  auto drive = [&](double seconds, const std::function<void()>& once = {}) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    bool done_once = false;
    faults::spin_until(bus, seconds + 1.0, [&] { return std::chrono::steady_clock::now() >= end; }, [&] {
      for (int k = 0; k < 2; ++k) {
        t += 20'000;
        bus.publish(channels::kOdometry, pose(0.0, 0.0, t));
        if (!done_once && once) {
          once();
          done_once = true;
        }
        if (t >= next_scan) {
          bus.publish(channels::kLidar, scan_at(next_scan));
          next_scan += 140'000;
        }
      }
    });
  };
  auto poses_after = [&](int64_t stamp) {
    std::lock_guard l(mu);
    return std::count_if(pose_stamps.begin(), pose_stamps.end(), [&](int64_t s) { return s > stamp; });
  };
  drive(1.5);
  ASSERT_GT(poses_after(0), 0) << "no SLAM_POSE at all";
  for (const int64_t jump : {int64_t{10'000'000}, int64_t{3'600'000'000}, std::numeric_limits<int64_t>::max()}) {
    SCOPED_TRACE(jump);
    int64_t injected_at = 0;
    drive(1.0, [&] {
      injected_at = t;
      const int64_t far = jump > std::numeric_limits<int64_t>::max() - t ? std::numeric_limits<int64_t>::max() : t + jump;
      bus.publish(channels::kOdometry, pose(0.0, 0.0, far));
    });
    EXPECT_GE(poses_after(injected_at), 4) << "SLAM_POSE stopped after an odometry stamped " << jump << " us ahead";
  }
  drive(1.2);  // a SLAM_STATUS after the faults
  {
    std::lock_guard l(mu);
    EXPECT_NE(last_status.find("clock_rejected=3"), std::string::npos) << "SLAM_STATUS: '" << last_status << "'";
  }
  EXPECT_EQ(slam.stop(), 0);
}

TEST(PlannerPlausibility, HostilePosesAndGoalsAreNotEchoed) {
  const std::string url = faults::udpm_url(7932);
  LcmBus bus(url);
  std::mutex mu;
  std::vector<m::path2D_t> paths;
  bus.subscribe<m::path2D_t>(channels::kControllerPath, [&](const m::path2D_t& p) {
    std::lock_guard l(mu);
    paths.push_back(p);
  });
  ChildProcess server({kBin + "/motion_planning_server", "--lcm-url", url});
  auto request = [&](double gx) {
    m::planner_request_t r{};
    r.utime = now_utime();
    r.goal = pose(gx, 0.0, r.utime);
    r.require_plan = 0;
    bus.publish(channels::kPathRequest, r);
  };
  auto count = [&] {
    std::lock_guard l(mu);
    return paths.size();
  };
  // Up: a good pose and a good request are answered.
  ASSERT_TRUE(faults::spin_until(bus, 10.0, [&] { return count() > 0; }, [&] {
    bus.publish(channels::kSlamPose, pose(0.5, 0.5, now_utime()));
    request(1.0);
  }));
  // A hostile pose, then a good request: answered from the last good pose.
  bus.publish(channels::kSlamPose, pose(1e30, 0.0, now_utime()));
  bus.publish(channels::kSlamPose, pose(0.0, -4e27, now_utime()));
  const size_t n = count();
  ASSERT_TRUE(faults::spin_until(bus, 5.0, [&] { return count() > n; }, [&] { request(2.0); }));
  // A hostile goal: no answer; the next good one is answered.
  for (double g : {1e30, -2e4}) request(g);
  const size_t n2 = count();
  ASSERT_TRUE(faults::spin_until(bus, 5.0, [&] { return count() > n2; }, [&] { request(3.0); }));
  {
    std::lock_guard l(mu);
    for (const auto& p : paths) {
      for (const auto& q : p.path) {
        EXPECT_LE(std::abs(q.x), 10.0f);
        EXPECT_LE(std::abs(q.y), 10.0f);
      }
    }
  }
  EXPECT_EQ(server.stop(), 0);
}
