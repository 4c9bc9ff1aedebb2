// The LCM fuzzer against the running programs: each one gets BOTLAB_FUZZ_MESSAGES (default
// 10^4; 10^6 under `ctest -L fuzz`) hostile messages spread over every channel it subscribes to
// (lcm_fuzzer.hpp: random bytes behind valid fingerprints, NaN / Inf, extreme counts and sizes,
// time jumps). Meanwhile everything it publishes must stay finite and plausible; afterwards it
// must still answer a good message, and exit 0 on SIGTERM.
#include <gtest/gtest.h>


#include <mbot_lcm_msgs/exploration_status_t.hpp>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/mbot_encoders_t.hpp>
#include <mbot_lcm_msgs/mbot_message_received_t.hpp>
#include <mbot_lcm_msgs/mbot_motor_pwm_t.hpp>
#include <mbot_lcm_msgs/mbot_motor_vel_t.hpp>
#include <mbot_lcm_msgs/mbot_slam_reset_t.hpp>
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/path2D_t.hpp>
#include <mbot_lcm_msgs/planner_request_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/timestamp_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>
#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "common/channels.hpp"
#include "common/lcm_codec.hpp"
#include "common/map_file.hpp"
#include "common/plausibility.hpp"
#include "common/time.hpp"
#include "faults/fault_helpers.hpp"
#include "faults/lcm_fuzzer.hpp"
#include "support/process_helpers.hpp"

using namespace botlab;
namespace m = mbot_lcm_msgs;

namespace {

int64_t fuzz_messages() {
  const char* env = std::getenv("BOTLAB_FUZZ_MESSAGES");
  return env != nullptr ? std::atoll(env) : 10'000;
}

m::pose2D_t pose(double x, double y, int64_t utime) {
  m::pose2D_t p{};
  p.utime = utime;
  p.x = static_cast<float>(x);
  p.y = static_cast<float>(y);
  return p;
}

m::lidar_t scan(int64_t utime) {
  m::lidar_t s{};
  s.utime = utime;
  s.num_ranges = 90;
  for (int i = 0; i < 90; ++i) {
    s.ranges.push_back(1.0f + 0.01f * static_cast<float>(i % 7));
    s.thetas.push_back(static_cast<float>(i) * 0.0698f);
    s.times.push_back(utime - (89 - i) * 1000);
    s.intensities.push_back(1.0f);
  }
  return s;
}

m::occupancy_grid_t grid_message() {
  OccupancyGrid g(40, 40, 0.05, -1.0, -1.0, -100);
  for (int x = 0; x < 40; ++x) g(x, 0) = g(x, 39) = g(0, x) = g(39, x) = 100;
  return to_lcm(g, now_utime());
}

template <class Msg>
std::vector<uint8_t> bytes(const Msg& msg) {
  return encode_message(msg);
}

struct Channel {
  const char* name;
  std::vector<uint8_t> good;
};

struct Case {
  std::string program;
  std::vector<std::string> args;
  std::vector<Channel> inputs;
  const char* alive_channel;
  std::function<void(LcmBus&)> stimulus;  // makes it publish on alive_channel
  std::vector<std::string> outputs = {};     // checked: finite and plausible (SLAM_POSE, CONTROLLER_PATH, MBOT_VEL_CMD)
};

class OutputChecks {
 public:
  OutputChecks(LcmBus& bus, const std::vector<std::string>& outputs) {
    for (const std::string& c : outputs) {
      if (c == channels::kSlamPose) {
        bus.subscribe<m::pose2D_t>(c, [this](const m::pose2D_t& p) { check_pose(p, "SLAM_POSE"); });
      } else if (c == channels::kControllerPath) {
        bus.subscribe<m::path2D_t>(c, [this](const m::path2D_t& p) {
          ++paths;
          for (const auto& q : p.path) check_pose(q, "CONTROLLER_PATH");
        });
      } else if (c == channels::kVelCmd) {
        bus.subscribe<m::twist2D_t>(c, [this](const m::twist2D_t& v) {
          if (!limits_.velocity(v.vx, v.vy, v.wz)) ++bad;
        });
      }
    }
  }
  std::atomic<int64_t> bad{0};
  std::atomic<int64_t> paths{0};

 private:
  void check_pose(const m::pose2D_t& p, const char*) {
    if (!limits_.pose(p.x, p.y, p.theta)) ++bad;
  }
  PlausibleLimits limits_;
};

void fuzz(LcmBus& bus, const std::vector<Channel>& inputs, int64_t n, uint64_t seed) {
  faults::LcmFuzzer fz(seed);
  for (int64_t i = 0; i < n; ++i) {
    const Channel& c = inputs[static_cast<size_t>(i) % inputs.size()];
    const auto msg = fz.mutate(c.good, now_utime());
    bus.publish_raw(c.name, msg.data(), static_cast<int64_t>(msg.size()));
    if (i % 64 == 63) {
      while (bus.handle_timeout(0) > 0) {
      }
    }
  }
}

void run_case(const Case& c, int port, const std::function<bool(LcmBus&)>& answers_good_message) {
  const std::string url = faults::udpm_url(port);
  LcmBus bus(url);
  OutputChecks out(bus, c.outputs);
  std::atomic<int> seen{0};
  bus.subscribe_raw(c.alive_channel, [&](const void*, int64_t) { ++seen; });
  std::vector<std::string> args{std::string(BOTLAB_BIN_DIR) + "/" + c.program, "--lcm-url", url};
  args.insert(args.end(), c.args.begin(), c.args.end());
  const std::string output = ::testing::TempDir() + "lcm_fuzz_" + c.program + "_" + std::to_string(::getpid()) + ".out";
  botlab::testing::ChildProcess child(args, output);
  ASSERT_TRUE(faults::spin_until(bus, 20.0, [&] { return seen > 0; }, [&] {
    if (c.stimulus) c.stimulus(bus);
  })) << c.program << " did not come up";
  const int64_t n = fuzz_messages();
  fuzz(bus, c.inputs, n, static_cast<uint64_t>(port));
  // wait_exit(0) of an ended process: its exit code, or 128 + the signal that ended it.
  ASSERT_TRUE(child.running()) << c.program << " died during " << n << " fuzz messages: status " << child.wait_exit(0)
                               << " (its output: " << output << ")";
  EXPECT_TRUE(answers_good_message(bus)) << c.program << " does not answer a good message after the fuzz";
  EXPECT_EQ(out.bad, 0) << c.program << " published non-finite or implausible values";
  EXPECT_EQ(child.stop(), 0) << c.program << " after the fuzz";
  std::printf("[ figures ] %s: %lld fuzz messages on %zu channels, still answering\n", c.program.c_str(),
              static_cast<long long>(n), c.inputs.size());
}

}  // namespace

TEST(LcmFuzz, MotionController) {
  const int64_t now = now_utime();
  Case c{"mbot_motion_controller", {}, {}, channels::kVelCmd, [](LcmBus& bus) {
           m::timestamp_t t{};
           t.utime = now_utime();
           bus.publish(channels::kTimesync, t);
         }};
  m::path2D_t path{};
  path.utime = now;
  path.path = {pose(0, 0, now), pose(0.5, 0, now), pose(0.5, 0.5, now)};
  path.path_length = 3;
  m::timestamp_t ts{};
  ts.utime = now;
  c.outputs = {channels::kVelCmd};
  c.inputs = {{channels::kControllerPath, bytes(path)}, {channels::kSlamPose, bytes(pose(0.1, 0.2, now))},
              {channels::kOdometry, bytes(pose(0.1, 0.2, now))}, {channels::kTimesync, bytes(ts)}};
  run_case(c, 7920, [](LcmBus& bus) {
    std::atomic<int64_t> acked{-1};
    bus.subscribe<m::mbot_message_received_t>(channels::kMessageConfirm,
                                              [&](const m::mbot_message_received_t& a) { acked = a.creation_time; });
    const int64_t u = now_utime() + 12345;
    m::path2D_t p{};
    p.utime = u;
    p.path = {pose(0, 0, u), pose(0.3, 0, u)};
    p.path_length = 2;
    return faults::spin_until(bus, 10.0, [&] { return acked == u; }, [&] {
      m::timestamp_t t{};
      t.utime = now_utime();
      bus.publish(channels::kTimesync, t);
      bus.publish(channels::kControllerPath, p);
    });
  });
}

TEST(LcmFuzz, MotionPlanningServer) {
  const int64_t now = now_utime();
  m::planner_request_t req{};
  req.utime = now;
  req.goal = pose(0.5, 0.5, now);
  req.require_plan = 1;
  auto stimulus = [](LcmBus& bus) {
    bus.publish(channels::kSlamPose, pose(0.1, 0.1, now_utime()));
    m::planner_request_t r{};
    r.utime = now_utime();
    r.goal = pose(0.5, 0.5, r.utime);
    r.require_plan = 0;
    bus.publish(channels::kPathRequest, r);
  };
  Case c{"motion_planning_server", {}, {}, channels::kControllerPath, stimulus};
  c.outputs = {channels::kControllerPath};
  c.inputs = {{channels::kSlamMap, bytes(grid_message())}, {channels::kSlamPose, bytes(pose(0.1, 0.1, now))},
              {channels::kPathRequest, bytes(req)}};
  run_case(c, 7921, [&](LcmBus& bus) {
    std::atomic<int> ok{0};
    bus.subscribe<m::path2D_t>(channels::kControllerPath, [&](const m::path2D_t& p) {
      if (p.path_length == 2 && std::abs(p.path[0].x - 0.1f) < 1e-4f && std::abs(p.path[1].x - 0.5f) < 1e-4f) ++ok;
    });
    return faults::spin_until(bus, 10.0, [&] { return ok > 0; }, [&] { stimulus(bus); });
  });
}

TEST(LcmFuzz, Exploration) {
  const int64_t now = now_utime();
  m::mbot_message_received_t ack{};
  ack.utime = now;
  ack.creation_time = now;
  ack.channel = channels::kControllerPath;
  Case c{"exploration", {"--keep-running"}, {}, channels::kExplorationStatus, {}};
  c.outputs = {channels::kControllerPath};
  c.inputs = {{channels::kSlamMap, bytes(grid_message())}, {channels::kSlamPose, bytes(pose(0.1, 0.1, now))},
              {channels::kMessageConfirm, bytes(ack)}};
  run_case(c, 7922, [](LcmBus& bus) {
    std::atomic<int> statuses{0};
    bus.subscribe_raw(channels::kExplorationStatus, [&](const void*, int64_t) { ++statuses; });
    const m::occupancy_grid_t g = grid_message();
    return faults::spin_until(bus, 10.0, [&] { return statuses > 0; }, [&] {
      bus.publish(channels::kSlamMap, g);
      bus.publish(channels::kSlamPose, pose(0.1, 0.1, now_utime()));
    });
  });
}

TEST(LcmFuzz, MbotSlam) {
  const int64_t now = now_utime();
  m::mbot_slam_reset_t reset{};
  reset.utime = now;
  reset.slam_mode = 3;
  reset.retain_pose = false;
  Case c{"mbot_slam",
         {"--num-particles", "50", "--mapping.width_m", "6", "--mapping.height_m", "6", "--mapping.origin_x", "-3",
          "--mapping.origin_y", "-3"},
         {},
         channels::kSlamStatus,
         {}};
  // (SLAM_POSE is an input only in mapping-only mode; here it is the output that is checked.)
  c.outputs = {channels::kSlamPose};
  c.inputs = {{channels::kLidar, bytes(scan(now))}, {channels::kOdometry, bytes(pose(0.1, 0.1, now))},
              {channels::kSystemReset, bytes(reset)}};
  run_case(c, 7923, [&](LcmBus& bus) {
    std::atomic<int64_t> newest{0};
    bus.subscribe<m::pose2D_t>(channels::kSlamPose, [&](const m::pose2D_t& p) { newest = p.utime; });
    // Back to full SLAM from a clean start (the fuzz may have switched modes, to mapping-only
    // for one, which publishes no pose), then a short drive. The reset is sent again every second:
    // LCM is UDP, and right after the flood SLAM's receive buffer may still be full and drop it.
    m::mbot_slam_reset_t r{};
    r.slam_mode = 3;
    r.retain_pose = false;
    const int64_t t0 = now_utime();
    int64_t t = t0;
    int ticks = 0;
    return faults::spin_until(bus, 15.0, [&] { return newest > t0; }, [&] {
      if (ticks++ % 20 == 0) {
        r.utime = now_utime();
        bus.publish(channels::kSystemReset, r);
      }
      for (int k = 0; k < 5; ++k) {
        t += 20'000;
        bus.publish(channels::kOdometry, pose(0.0, 0.0, t));
      }
      bus.publish(channels::kLidar, scan(t - 10'000));
    });
  });
}

TEST(LcmFuzz, SerialBridge) {
  const int64_t now = now_utime();
  m::timestamp_t ts{};
  ts.utime = now;
  m::twist2D_t v{};
  v.utime = now;
  m::mbot_motor_vel_t mv{};
  mv.utime = now;
  m::mbot_motor_pwm_t pwm{};
  pwm.utime = now;
  m::mbot_encoders_t enc{};
  enc.utime = now;
  Case c{"mbot_lcm_serial", {"--device", "/nonexistent/botlab-fuzz-tty"}, {}, channels::kTimesync, {}};
  c.inputs = {{channels::kTimesync, bytes(ts)},         {channels::kVelCmd, bytes(v)},
              {channels::kMotorVelCmd, bytes(mv)},      {channels::kMotorPwmCmd, bytes(pwm)},
              {channels::kOdometryReset, bytes(pose(0, 0, now))}, {channels::kEncodersReset, bytes(enc)}};
  run_case(c, 7924, [](LcmBus& bus) {
    // The bridge publishes MBOT_TIMESYNC once a second; the fuzz has stopped, so the next one is its.
    while (bus.handle_timeout(0) > 0) {
    }
    std::atomic<int> got{0};
    bus.subscribe<m::timestamp_t>(channels::kTimesync, [&](const m::timestamp_t& t) {
      if (std::abs(span_us(now_utime(), t.utime)) < 5e6) ++got;
    });
    return faults::spin_until(bus, 5.0, [&] { return got > 0; });
  });
}
