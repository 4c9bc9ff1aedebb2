// The faults against the running programs: a .map path that is a device or a FIFO makes every
// loader fail at once (no hang, no memory growth).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/mbot_slam_reset_t.hpp>
#include <mbot_lcm_msgs/path2D_t.hpp>
#include <mbot_lcm_msgs/planner_request_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/slam_status_t.hpp>
#include <signal.h>
#include <spawn.h>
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

extern char** environ;

using namespace botlab;
namespace fs = std::filesystem;
namespace m = mbot_lcm_msgs;

namespace {

const std::string kBin = BOTLAB_BIN_DIR;

class Child {
 public:
  explicit Child(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    if (posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  /// The exit status within timeout_s, -2 if still running (then killed), -1 if killed by a signal.
  int wait(double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
      int st = 0;
      if (::waitpid(pid_, &st, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -2;
  }
  int terminate() {
    if (pid_ > 0) ::kill(pid_, SIGTERM);
    return wait(5.0);
  }

 private:
  pid_t pid_ = -1;
};

fs::path special_files_dir() {
  const fs::path dir = fs::temp_directory_path() / ("botlab_special_maps_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  if (!fs::exists(dir / "zero.map")) fs::create_symlink("/dev/zero", dir / "zero.map");
  if (!fs::exists(dir / "urandom.map")) fs::create_symlink("/dev/urandom", dir / "urandom.map");
  if (!fs::exists(dir / "fifo.map")) ::mkfifo((dir / "fifo.map").c_str(), 0600);
  return dir;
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
      Child slam({kBin + "/mbot_slam", "--lcm-url", "memq://", "--localization-only", "--map", f});
      EXPECT_GT(slam.wait(10.0), 0) << "mbot_slam --map";
    }
    {
      Child eval({kBin + "/slam_eval", "--estimate", estimate, "--map", repo + "/logs/drive_square.map",
                  "--truth-map", f});
      EXPECT_GT(eval.wait(20.0), 0) << "slam_eval --truth-map";
    }
    {
      Child sim({kBin + "/sim_offline", "--out", (dir / "out.log").string(), "--sim.world", f, "--duration", "1"});
      EXPECT_GT(sim.wait(10.0), 0) << "sim_offline --sim.world";
    }
  }
  // astar_test reads <name>.map from its data directory.
  const fs::path data = dir / "astar";
  fs::create_directories(data);
  if (!fs::exists(data / "convex.map")) ::mkfifo((data / "convex.map").c_str(), 0600);
  Child astar({kBin + "/astar_test", "--data-dir", data.string(), "--only", "convex"});
  EXPECT_GT(astar.wait(10.0), 0) << "astar_test on a FIFO (-2: it hangs)";
}

TEST(SpecialMapFiles, SystemResetWithADeviceMapIsRefusedAndSlamGoesOn) {
  const fs::path dir = special_files_dir();
  const std::string url = faults::udpm_url(7930);
  LcmBus bus(url);
  std::atomic<int> statuses{0};
  bus.subscribe_raw(channels::kSlamStatus, [&](const void*, int64_t) { ++statuses; });
  Child slam({kBin + "/mbot_slam", "--lcm-url", url, "--num-particles", "20"});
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
  EXPECT_EQ(slam.terminate(), 0);
}
