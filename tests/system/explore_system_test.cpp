// The closed loop end to end: scripts/explore_sim.sh runs the whole stack as separate
// processes (mbot_sim with the emulated Pico on a pty, mbot_lcm_serial, mbot_slam,
// exploration, mbot_motion_controller, lcm-logger) on a small seeded maze until
// EXPLORATION_STATUS COMPLETED, and explore_eval scores the recorded log. Checked: the run
// completed, >= 95 % of the reachable free space is explored in the final SLAM_MAP, the robot
// ends within 5 cm of home (TRUE_POSE), and no process outlives the script (also when it is
// interrupted). LCM ports 7780-7799.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "support/process_helpers.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kScript = std::string(BOTLAB_REPO_DIR) + "/scripts/explore_sim.sh";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("botlab_system_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

using botlab::testing::ChildProcess;
using botlab::testing::read_text_file;

/// Waits for the script up to `timeout_s`; its exit code, or -2 on timeout (then it is stopped:
/// the script stops its whole stack on SIGTERM).
int finish(ChildProcess& script, double timeout_s) {
  const int code = script.wait_exit(timeout_s);
  if (code == -2) script.stop(60.0);
  return code;
}

/// Processes whose command line mentions `needle` (the run's output directory is on every
/// command line the script starts).
std::vector<std::string> processes_mentioning(const std::string& needle) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "cmdline", std::ios::binary);
    std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (char& c : cmd) {
      if (c == '\0') c = ' ';
    }
    if (cmd.find(needle) != std::string::npos) found.push_back(name + ": " + cmd);
  }
  return found;
}

bool wait_for_file_content(const fs::path& p, const std::string& text, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (read_text_file(p).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

}  // namespace

// A 3 x 3 tile maze (1.83 m x 1.83 m, no extra openings: inner walls and dead ends), explored to
// COMPLETED and home again. Scanning 2 s per target instead of the report's 10 s keeps it short.
TEST(ExploreSystem, SmallMazeCompletesExploresAndReturnsHome) {
  const fs::path dir = fresh_dir("explore");
  ChildProcess script({"/bin/bash", kScript, "--out", dir.string(), "--seed", "2", "--columns", "3", "--rows", "3",
                       "--openings", "0", "--scan-time", "2", "--lcm-url", "udpm://239.255.76.67:7780?ttl=0", "--bin",
                       BOTLAB_BIN_DIR, "--timeout", "240"},
                      (dir / "script.out").string());
  const int code = finish(script, 300.0);
  const std::string out = read_text_file(dir / "script.out");
  std::cout << out;
  EXPECT_EQ(code, 0) << out << "\nexploration log:\n" << read_text_file(dir / "exploration.log");
  EXPECT_TRUE(processes_mentioning(dir.string()).empty()) << "orphans: " << processes_mentioning(dir.string()).front();
  ASSERT_TRUE(fs::exists(dir / "report.json")) << out;
  const auto report = nlohmann::json::parse(read_text_file(dir / "report.json"));
  EXPECT_TRUE(report["completed"].get<bool>());
  EXPECT_GE(report["explored_share"].get<double>(), 0.95);
  ASSERT_FALSE(report["home_distance_m"].is_null());
  EXPECT_LE(report["home_distance_m"].get<double>(), 0.05);
  EXPECT_GT(report["paths_confirmed"].get<int64_t>(), 0);
  EXPECT_GT(report["reachable_area_m2"].get<double>(), 2.5);  // the whole 3 x 3 maze, not one room
  EXPECT_TRUE(fs::exists(dir / "map.png"));
  std::cout << report.dump(2) << "\n";
  if (!HasFailure()) fs::remove_all(dir);  // the log holds every SLAM_MAP: keep it only to debug
}

// Interrupted while running: every process of the stack is stopped, none left behind.
TEST(ExploreSystem, InterruptStopsEveryProcess) {
  const fs::path dir = fresh_dir("interrupt");
  ChildProcess script({"/bin/bash", kScript, "--out", dir.string(), "--seed", "1", "--columns", "2", "--rows", "2",
                       "--lcm-url", "udpm://239.255.76.67:7781?ttl=0", "--bin", BOTLAB_BIN_DIR, "--timeout", "120"},
                      (dir / "script.out").string());
  // Running once SLAM reports it is up and the bridge has opened the pty.
  ASSERT_TRUE(wait_for_file_content(dir / "bridge.log", "opened", 30.0)) << read_text_file(dir / "script.out");
  ASSERT_TRUE(wait_for_file_content(dir / "slam.log", "full_slam", 30.0)) << read_text_file(dir / "slam.log");
  EXPECT_FALSE(processes_mentioning(dir.string()).empty());
  script.signal(SIGTERM);
  EXPECT_EQ(finish(script, 30.0), 130) << read_text_file(dir / "script.out");
  EXPECT_TRUE(processes_mentioning(dir.string()).empty()) << "orphans: " << processes_mentioning(dir.string()).front();
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(ExploreSystem, BadArgumentsAreUsageErrors) {
  const fs::path dir = fresh_dir("usage");
  ChildProcess no_out({"/bin/bash", kScript, "--seed", "1"}, (dir / "a.out").string());
  EXPECT_EQ(finish(no_out, 30.0), 2);
  ChildProcess multicast_ttl({"/bin/bash", kScript, "--out", dir.string(), "--lcm-url", "udpm://239.255.76.67:7782?ttl=1"},
                             (dir / "b.out").string());
  EXPECT_EQ(finish(multicast_ttl, 30.0), 2);
  ChildProcess bogus({"/bin/bash", kScript, "--out", dir.string(), "--bogus"}, (dir / "c.out").string());
  EXPECT_EQ(finish(bogus, 30.0), 2);
  EXPECT_TRUE(processes_mentioning(dir.string()).empty());
  fs::remove_all(dir);
}
