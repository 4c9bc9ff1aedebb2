// Every long-running LCM program exits 0 on SIGTERM and on SIGINT, also while it waits in LCM
// (the signal interrupts select(): that is no "LCM handle failed"). Each case first proves the
// program is up and serving (it answered or published on the bus), then signals it.
#include <gtest/gtest.h>

#include <mbot_lcm_msgs/exploration_status_t.hpp>
#include <mbot_lcm_msgs/path2D_t.hpp>
#include <mbot_lcm_msgs/planner_request_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/slam_status_t.hpp>
#include <mbot_lcm_msgs/timestamp_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <atomic>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "common/channels.hpp"
#include "common/time.hpp"
#include "faults/fault_helpers.hpp"

extern char** environ;

using namespace botlab;

namespace {

struct Program {
  std::string name;
  std::vector<std::string> args;
  const char* alive_channel;                     // the program publishes here once it serves
  std::function<void(LcmBus&)> stimulus = {};  // what makes it publish (re-sent every 50 ms)
};

mbot_lcm_msgs::pose2D_t pose_now() {
  mbot_lcm_msgs::pose2D_t p{};
  p.utime = now_utime();
  return p;
}

std::vector<Program> programs() {
  auto timesync = [](LcmBus& bus) {
    mbot_lcm_msgs::timestamp_t t{};
    t.utime = now_utime();
    bus.publish(channels::kTimesync, t);
  };
  auto odometry = [](LcmBus& bus) { bus.publish(channels::kOdometry, pose_now()); };
  return {
      {"mbot_slam", {}, channels::kSlamStatus},
      {"motion_planning_server", {}, channels::kControllerPath,
       [](LcmBus& bus) {
         bus.publish(channels::kSlamPose, pose_now());
         mbot_lcm_msgs::planner_request_t req{};
         req.utime = now_utime();
         req.goal = pose_now();
         req.goal.x = 1.0f;
         req.require_plan = 0;
         bus.publish(channels::kPathRequest, req);
       }},
      {"exploration", {}, channels::kExplorationStatus},
      {"mbot_motion_controller", {}, channels::kVelCmd, timesync},
      {"drive_square", {"--timeout", "60"}, channels::kControllerPath, odometry},
      {"drive_maze", {"--timeout", "60"}, channels::kControllerPath, odometry},
      {"mbot_sim", {}, channels::kTruePose},
  };
}

class SignalExit : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(SignalExit, ExitsZero) {
  const auto [index, sig] = GetParam();
  const Program prog = programs().at(static_cast<size_t>(index));
  const std::string url = faults::udpm_url(7900 + 2 * index + (sig == SIGINT ? 1 : 0));
  std::vector<std::string> args{std::string(BOTLAB_BIN_DIR) + "/" + prog.name, "--lcm-url", url};
  args.insert(args.end(), prog.args.begin(), prog.args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  LcmBus bus(url);
  std::atomic<int> seen{0};
  bus.subscribe_raw(prog.alive_channel, [&](const void*, int64_t) { ++seen; });
  pid_t pid = -1;
  ASSERT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0) << prog.name;
  const bool up = faults::spin_until(bus, 20.0, [&] { return seen > 0; }, [&] {
    if (prog.stimulus) prog.stimulus(bus);
  });
  EXPECT_TRUE(up) << prog.name << " published nothing on " << prog.alive_channel;
  ::kill(pid, sig);
  int status = 0;
  pid_t done = 0;
  for (int i = 0; i < 500 && done == 0; ++i) {  // up to 5 s
    done = ::waitpid(pid, &status, WNOHANG);
    if (done == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (done == 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    FAIL() << prog.name << " did not exit within 5 s of signal " << sig;
  }
  ASSERT_TRUE(WIFEXITED(status)) << prog.name << " died of signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0) << prog.name << " after signal " << sig;
}

std::string case_name(const ::testing::TestParamInfo<std::tuple<int, int>>& info) {
  std::string n = programs().at(static_cast<size_t>(std::get<0>(info.param))).name;
  return n + (std::get<1>(info.param) == SIGINT ? "_SIGINT" : "_SIGTERM");
}

INSTANTIATE_TEST_SUITE_P(Programs, SignalExit,
                         ::testing::Combine(::testing::Range(0, 7), ::testing::Values(SIGTERM, SIGINT)), case_name);

}  // namespace
