// Process-level tests over LCM (udpm ports 7720-7739): motion_planning_server answers
// PATH_REQUEST on the latest map and pose and survives malformed input; exploration re-sends its
// path until MSG_CONFIRM and reports EXPLORATION_STATUS up to COMPLETED.
#include <gtest/gtest.h>

#include <mbot_lcm_msgs/exploration_status_t.hpp>
#include <mbot_lcm_msgs/mbot_message_received_t.hpp>
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/path2D_t.hpp>
#include <mbot_lcm_msgs/planner_request_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "common/channels.hpp"
#include "common/lcm_bus.hpp"
#include "common/map_file.hpp"
#include "common/time.hpp"
#include "support/process_helpers.hpp"

using namespace botlab;

namespace {

std::string url_for(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

using botlab::testing::ChildProcess;

/// Handles LCM until `done()` or the deadline, calling `tick` every 100 ms (to re-publish).
bool spin_until(LcmBus& bus, std::chrono::milliseconds timeout, const std::function<bool()>& done,
                const std::function<void()>& tick = {}) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  auto next_tick = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    if (tick && std::chrono::steady_clock::now() >= next_tick) {
      tick();
      next_tick += std::chrono::milliseconds(100);
    }
    bus.handle_timeout(20);
  }
  return done();
}

mbot_lcm_msgs::pose2D_t pose_msg(double x, double y) {
  mbot_lcm_msgs::pose2D_t p;
  p.utime = now_utime();
  p.x = static_cast<float>(x);
  p.y = static_cast<float>(y);
  p.theta = 0;
  return p;
}

}  // namespace

TEST(MotionPlanningServer, AnswersPathRequestsOnTheLatestMapAndPose) {
  const std::string url = url_for(7721);
  ChildProcess server({std::string(BOTLAB_BIN_DIR) + "/motion_planning_server", "--lcm-url", url});
  ASSERT_TRUE(server.started());
  LcmBus bus(url);
  std::vector<mbot_lcm_msgs::path2D_t> paths;
  bus.subscribe<mbot_lcm_msgs::path2D_t>(channels::kControllerPath,
                                         [&](const mbot_lcm_msgs::path2D_t& p) { paths.push_back(p); });
  // A 4 m x 4 m free room with a wall across the middle, open at its east end.
  OccupancyGrid g(80, 80, 0.05, -2.0, -2.0, -100);
  for (int x = 0; x < 60; ++x) g(x, 40) = 100;
  const auto map_msg = to_lcm(g, now_utime());
  mbot_lcm_msgs::planner_request_t req;
  req.goal = pose_msg(-1.5, 1.0);
  req.require_plan = 1;
  const uint8_t garbage[] = {0xde, 0xad, 0xbe, 0xef, 1, 2, 3};
  const bool got = spin_until(bus, std::chrono::seconds(15), [&] { return !paths.empty(); }, [&] {
    bus.publish_raw(channels::kSlamMap, garbage, sizeof garbage);  // malformed input first
    bus.publish(channels::kSlamMap, map_msg);
    bus.publish(channels::kSlamPose, pose_msg(-1.5, -1.0));
    req.utime = now_utime();
    bus.publish(channels::kPathRequest, req);
  });
  ASSERT_TRUE(got) << "no CONTROLLER_PATH within 15 s";
  const auto& p = paths.front();
  ASSERT_GE(p.path_length, 3);  // around the wall
  ASSERT_EQ(p.path_length, static_cast<int>(p.path.size()));
  EXPECT_NEAR(p.path.front().x, -1.5, 1e-5);
  EXPECT_NEAR(p.path.front().y, -1.0, 1e-5);
  EXPECT_NEAR(p.path.back().x, -1.5, 1e-5);
  EXPECT_NEAR(p.path.back().y, 1.0, 1e-5);
  bool went_around = false;
  for (const auto& q : p.path) went_around |= q.x > 1.0;
  EXPECT_TRUE(went_around);
  // A NaN pose is dropped: the server still answers from the last good pose.
  paths.clear();
  const bool again = spin_until(bus, std::chrono::seconds(10), [&] { return !paths.empty(); }, [&] {
    auto bad = pose_msg(0, 0);
    bad.x = std::nanf("");
    bus.publish(channels::kSlamPose, bad);
    req.utime = now_utime();
    bus.publish(channels::kPathRequest, req);
  });
  ASSERT_TRUE(again);
  EXPECT_NEAR(paths.front().path.front().x, -1.5, 1e-5);
  EXPECT_TRUE(server.running());
}

TEST(ExplorationProcess, ResendsUntilConfirmedThenCompletesAtHome) {
  const std::string url = url_for(7722);
  ChildProcess proc({std::string(BOTLAB_BIN_DIR) + "/exploration", "--lcm-url", url, "--scan_time_s", "0.2",
                "--resend_period_s", "0.3"});
  ASSERT_TRUE(proc.started());
  LcmBus bus(url);
  std::vector<mbot_lcm_msgs::path2D_t> paths;
  std::vector<mbot_lcm_msgs::exploration_status_t> statuses;
  bus.subscribe<mbot_lcm_msgs::path2D_t>(channels::kControllerPath,
                                         [&](const mbot_lcm_msgs::path2D_t& p) { paths.push_back(p); });
  bus.subscribe<mbot_lcm_msgs::exploration_status_t>(
      channels::kExplorationStatus, [&](const mbot_lcm_msgs::exploration_status_t& s) { statuses.push_back(s); });
  // A walled 3 m x 2 m room; its east end is still unknown.
  OccupancyGrid g(60, 40, 0.05, 0.0, 0.0, -100);
  for (int x = 0; x < 60; ++x) g(x, 0) = g(x, 39) = 100;
  for (int y = 0; y < 40; ++y) g(0, y) = 100;
  for (int y = 1; y < 39; ++y)
    for (int x = 50; x < 60; ++x) g(x, y) = 0;
  mbot_lcm_msgs::pose2D_t pose = pose_msg(0.5, 1.0);
  const auto same_utime_twice = [&] {
    for (size_t i = 1; i < paths.size(); ++i)
      if (paths[i].utime == paths[0].utime) return true;
    return false;
  };
  ASSERT_TRUE(spin_until(bus, std::chrono::seconds(15), same_utime_twice, [&] {
    bus.publish(channels::kSlamMap, to_lcm(g, now_utime()));
    pose.utime = now_utime();
    bus.publish(channels::kSlamPose, pose);
  })) << "the path was not re-sent while unconfirmed";
  const auto path = paths.front();
  EXPECT_NEAR(path.path.front().x, 0.5, 1e-5);
  // Confirm it; drive to its end "kinematically", reveal the unknown end, drive home.
  mbot_lcm_msgs::mbot_message_received_t ack;
  ack.utime = now_utime();
  ack.creation_time = path.utime;
  ack.channel = channels::kControllerPath;
  bus.publish(channels::kMessageConfirm, ack);
  for (int y = 1; y < 39; ++y)
    for (int x = 50; x < 59; ++x) g(x, y) = -100;
  for (int y = 0; y < 40; ++y) g(59, y) = 100;
  pose.x = path.path.back().x;
  pose.y = path.path.back().y;
  const auto returning = [&] {
    for (const auto& s : statuses)
      if (s.state == mbot_lcm_msgs::exploration_status_t::STATE_RETURNING_HOME) return true;
    return false;
  };
  ASSERT_TRUE(spin_until(bus, std::chrono::seconds(15), returning, [&] {
    bus.publish(channels::kSlamMap, to_lcm(g, now_utime()));
    pose.utime = now_utime();
    bus.publish(channels::kSlamPose, pose);
  }));
  pose.x = 0.5f;
  pose.y = 1.0f;
  const auto completed = [&] {
    for (const auto& s : statuses)
      if (s.state == mbot_lcm_msgs::exploration_status_t::STATE_COMPLETED_EXPLORATION &&
          s.status == mbot_lcm_msgs::exploration_status_t::STATUS_COMPLETE)
        return true;
    return false;
  };
  ASSERT_TRUE(spin_until(bus, std::chrono::seconds(15), completed, [&] {
    pose.utime = now_utime();
    bus.publish(channels::kSlamPose, pose);
  }));
  int copies_after_ack = 0;
  for (size_t i = 0; i < paths.size(); ++i) copies_after_ack += paths[i].utime == path.utime ? 1 : 0;
  EXPECT_GE(copies_after_ack, 2);
  EXPECT_EQ(proc.wait_exit(10.0), 0);
  // Every state that finished reported STATUS_COMPLETE.
  for (int8_t s : {mbot_lcm_msgs::exploration_status_t::STATE_INITIALIZING,
                   mbot_lcm_msgs::exploration_status_t::STATE_EXPLORING_MAP,
                   mbot_lcm_msgs::exploration_status_t::STATE_RETURNING_HOME}) {
    bool seen = false;
    for (const auto& st : statuses)
      seen |= st.state == s && st.status == mbot_lcm_msgs::exploration_status_t::STATUS_COMPLETE;
    EXPECT_TRUE(seen) << "state " << static_cast<int>(s);
  }
}
