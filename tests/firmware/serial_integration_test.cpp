// Emulated Pico + the real bridge over a real pseudo-terminal + LCM (udpm ports 7700-7719).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <string>

#include <mbot_lcm_msgs/mbot_encoders_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/timestamp_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include "common/channels.hpp"
#include "common/lcm_bus.hpp"
#include "common/time.hpp"
#include "firmware/plant/rng.hpp"
#include "support/process_helpers.hpp"
#include "support/rate_figures.hpp"

using namespace botlab;
using botlab::testing::ChildProcess;
using botlab::testing::counter_value;
namespace msgs = mbot_lcm_msgs;

namespace {
const std::string kBin = BOTLAB_BIN_DIR;

std::string url(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

std::string pty_of(ChildProcess& emu) {
  std::string path;
  emu.wait_for(
      [&](const std::string& out, const std::string&) {
        const auto k = out.find("mbot_firmware_emu: pty ");
        if (k == std::string::npos) return false;
        const auto e = out.find('\n', k);
        if (e == std::string::npos) return false;
        path = out.substr(k + 23, e - k - 23);
        return true;
      },
      10.0);
  return path;
}

struct Sample {
  int64_t rx_us;  // test's monotonic receive time
  double a, b, c;
  int64_t utime = 0;  // the firmware's stamp (its own clock, offset to host time by the timesync)
};

/// Subscribes to the Pico topics and keeps what arrives.
struct Listener {
  explicit Listener(const std::string& lcm_url) : bus(lcm_url) {
    bus.subscribe<msgs::twist2D_t>(channels::kVel, [this](const msgs::twist2D_t& m) {
      vel.push_back({monotonic_us(), m.vx, m.wz, 0.0, m.utime});
    });
    bus.subscribe<msgs::pose2D_t>(channels::kOdometry, [this](const msgs::pose2D_t& m) {
      odo.push_back({monotonic_us(), m.x, m.y, m.theta, m.utime});
    });
    bus.subscribe<msgs::mbot_encoders_t>(channels::kEncoders, [this](const msgs::mbot_encoders_t& m) {
      enc.push_back({monotonic_us(), static_cast<double>(m.delta_ticks[0]), static_cast<double>(m.delta_ticks[1]),
                     static_cast<double>(m.delta_time), m.utime});
    });
  }
  LcmBus bus;
  std::vector<Sample> vel, odo, enc;
  int64_t last_cmd_us = 0;
  int64_t last_sync_us = 0;
  float cmd_vx = 0.0f, cmd_wz = 0.0f;
  bool send_commands = true;
  bool send_timesync = false;
  int64_t last_timesync_sent_us = 0;
  int64_t last_timesync_utime = 0;

  /// Handles messages and keeps the 20 Hz command stream (and, if asked, a 2 Hz timesync) going
  /// until pred() holds or the deadline passes.
  bool run_until(const std::function<bool()>& pred, double seconds) {
    const int64_t deadline = monotonic_us() + static_cast<int64_t>(seconds * 1e6);
    for (;;) {
      const int64_t now = monotonic_us();
      if (send_commands && now - last_cmd_us >= 50'000) {
        msgs::twist2D_t cmd{};
        cmd.utime = now_utime();
        cmd.vx = cmd_vx;
        cmd.wz = cmd_wz;
        bus.publish(channels::kVelCmd, cmd);
        last_cmd_us = now;
      }
      if (send_timesync && now - last_sync_us >= 500'000) {
        msgs::timestamp_t ts;
        ts.utime = now_utime();
        bus.publish(channels::kTimesync, ts);
        last_timesync_utime = ts.utime;
        last_sync_us = now;
        last_timesync_sent_us = now;
      }
      if (pred()) return true;
      if (now > deadline) return false;
      bus.handle_timeout(5);
    }
  }
  /// Runs for `seconds` of received telemetry time (a condition on the data, not a sleep).
  bool run_for(double seconds, double deadline_s) {
    const int64_t start = monotonic_us();
    const std::size_t n0 = odo.size();
    return run_until([&] { return odo.size() > n0 && odo.back().rx_us - start >= seconds * 1e6; }, deadline_s);
  }
};

struct Rig {
  std::unique_ptr<ChildProcess> emu, bridge;
  std::string pty;
  ~Rig() {
    // Diagnostics: the emulator's view (timesync losses, command timeouts, overruns).
    if (emu) {
      emu->stop();
      const auto k = emu->err().rfind("mbot_firmware_emu counters:");
      if (k != std::string::npos) std::printf("%s", emu->err().substr(k).c_str());
    }
  }
  void start(int port, std::vector<std::string> emu_args = {}, std::vector<std::string> bridge_args = {}) {
    emu = std::make_unique<ChildProcess>(kBin + "/mbot_firmware_emu", emu_args);
    ASSERT_TRUE(emu->started());
    pty = pty_of(*emu);
    ASSERT_FALSE(pty.empty()) << emu->err();
    bridge_args.insert(bridge_args.begin(), {"--device", pty, "--lcm-url", url(port)});
    bridge = std::make_unique<ChildProcess>(kBin + "/mbot_lcm_serial", bridge_args);
    ASSERT_TRUE(bridge->started());
  }
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

double mean(const std::vector<Sample>& s, int64_t from_us, double Sample::*field) {
  double sum = 0.0;
  int n = 0;
  for (const auto& x : s)
    if (x.rx_us >= from_us) sum += x.*field, ++n;
  return n > 0 ? sum / n : NAN;
}
}  // namespace

TEST(SerialIntegration, VelocityCommandIsFollowedByOdometryAndVel) {
  Rig rig;
  ASSERT_NO_FATAL_FAILURE(rig.start(7700));
  Listener l(url(7700));
  l.cmd_vx = 0.25f;
  l.cmd_wz = 0.5f;
  ASSERT_TRUE(l.run_until([&] { return !l.vel.empty(); }, 10.0)) << rig.bridge->err();
  ASSERT_TRUE(l.run_for(1.5, 10.0));  // settle
  const int64_t window_start = monotonic_us();
  const std::size_t odo_start = l.odo.size();
  ASSERT_TRUE(l.run_for(2.0, 10.0));
  // Robust to a loaded machine: the firmware's own stamps, and medians over 0.25 s sub-windows,
  // so one late-scheduled moment cannot stand for the whole window.
  std::vector<double> vxs, wzs, odo_vs, odo_ws;
  for (const auto& v : l.vel)
    if (v.rx_us >= window_start) vxs.push_back(v.a), wzs.push_back(v.b);
  std::size_t i0 = odo_start;
  for (std::size_t i = odo_start + 1; i < l.odo.size(); ++i) {
    if (l.odo[i].utime - l.odo[i0].utime < 250'000) continue;
    double path = 0.0, turned = 0.0;
    for (std::size_t k = i0 + 1; k <= i; ++k) {
      path += std::hypot(l.odo[k].a - l.odo[k - 1].a, l.odo[k].b - l.odo[k - 1].b);
      turned += std::remainder(l.odo[k].c - l.odo[k - 1].c, 2.0 * M_PI);
    }
    const double span = static_cast<double>(l.odo[i].utime - l.odo[i0].utime) * 1e-6;
    odo_vs.push_back(path / span);
    odo_ws.push_back(turned / span);
    i0 = i;
  }
  ASSERT_GE(odo_vs.size(), 6u);
  const double vx = median(vxs), wz = median(wzs), odo_v = median(odo_vs), odo_w = median(odo_ws);
  const double span = static_cast<double>(l.odo.back().utime - l.odo[odo_start].utime) * 1e-6;
  std::printf("[ figures ] MBOT_VEL vx %.4f m/s (err %.2f%%), wz %.4f rad/s (err %.2f%%); MBOT_ODOMETRY v %.4f (err %.2f%%), "
              "w %.4f (err %.2f%%) (medians over %.2f s, %zu odometry messages); means: vx %.4f wz %.4f\n",
              vx, 100 * (vx - 0.25) / 0.25, wz, 100 * (wz - 0.5) / 0.5, odo_v, 100 * (odo_v - 0.25) / 0.25, odo_w,
              100 * (odo_w - 0.5) / 0.5, span, l.odo.size() - odo_start, mean(l.vel, window_start, &Sample::a),
              mean(l.vel, window_start, &Sample::b));
  EXPECT_NEAR(vx, 0.25, 0.05 * 0.25);
  EXPECT_NEAR(wz, 0.5, 0.05 * 0.5);
  EXPECT_NEAR(odo_v, 0.25, 0.05 * 0.25);
  EXPECT_NEAR(odo_w, 0.5, 0.05 * 0.5);
  const double odo_rate = static_cast<double>(l.odo.size() - odo_start) / span;  // ~220 Hz telemetry
  std::printf("[ figures ] MBOT_ODOMETRY at %.1f Hz\n", odo_rate);
  if (botlab::testing::assert_rates()) {
    EXPECT_GT(odo_rate, 180.0);
  }
}

TEST(SerialIntegration, StoppingTimesyncStopsTheWheelsWithin1100ms) {
  Rig rig;
  ASSERT_NO_FATAL_FAILURE(rig.start(7701, {}, {"--bridge.publish_timesync", "false"}));
  Listener l(url(7701));
  l.send_timesync = true;  // the test is the only timesync source
  l.cmd_vx = 0.25f;
  l.cmd_wz = 0.0f;
  ASSERT_TRUE(l.run_until([&] { return !l.enc.empty(); }, 10.0)) << rig.bridge->err();
  ASSERT_TRUE(l.run_for(1.5, 10.0));
  ASSERT_GT(l.enc.size(), 50u);
  double moving = 0.0;
  for (std::size_t i = l.enc.size() - 50; i < l.enc.size(); ++i) moving = std::max(moving, std::abs(l.enc[i].a));
  ASSERT_GT(moving, 5.0);   // wheels turning
  l.send_timesync = false;  // stop timesync; commands keep coming at 20 Hz
  const int64_t last_sync = l.last_timesync_sent_us;
  const int64_t last_sync_utime = l.last_timesync_utime;
  const std::size_t from = l.enc.size();
  ASSERT_TRUE(l.run_until([&] { return !l.enc.empty() && l.enc.back().rx_us - last_sync > 2'000'000; }, 10.0));
  // First encoder message after which both wheels stay still (30 ticks in a row with no counts).
  // Timed on the firmware's stamps, which put the last timesync's arrival at its utime: the
  // watchdog's own reaction, not the test's scheduling on a loaded machine.
  int64_t stopped_at = -1, stopped_rx = -1;
  for (std::size_t i = from; i + 30 < l.enc.size(); ++i) {
    bool still = true;
    for (std::size_t j = i; j < i + 30 && still; ++j) still = l.enc[j].a == 0.0 && l.enc[j].b == 0.0;
    if (still) {
      stopped_at = l.enc[i].utime;
      stopped_rx = l.enc[i].rx_us;
      break;
    }
  }
  ASSERT_GE(stopped_at, 0) << "wheels never stopped";
  const double stop_s = static_cast<double>(stopped_at - last_sync_utime) * 1e-6;
  std::printf("[ figures ] wheels stopped %.3f s after the firmware got the last timesync (%.3f s from sending it to "
              "seeing the stop; commands still arriving)\n",
              stop_s, static_cast<double>(stopped_rx - last_sync) * 1e-6);
  EXPECT_LE(stop_s, 1.1);
  EXPECT_GE(stop_s, 0.95);  // the timesync watchdog, not the command timeout
  // A new timesync brings the board back.
  l.send_timesync = true;
  const std::size_t n = l.enc.size();
  EXPECT_TRUE(l.run_until([&] { return l.enc.size() > n && std::abs(l.enc.back().a) > 5.0; }, 5.0));
}

TEST(SerialIntegration, GarbageOnTheLineIsDroppedAndCountedWhileFramesFlow) {
  Rig rig;
  ASSERT_NO_FATAL_FAILURE(rig.start(7702, {"--emulator.garbage_bytes_per_s", "3000"}));
  Listener l(url(7702));
  l.cmd_vx = 0.25f;
  l.cmd_wz = 0.5f;
  ASSERT_TRUE(l.run_until([&] { return !l.odo.empty(); }, 10.0)) << rig.bridge->err();
  // Garbage towards the Pico too: random bytes written into the line beside the bridge's frames.
  const int fd = ::open(rig.pty.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  plant::Rng rng(11);
  int64_t garbage_to_pico = 0;
  for (int k = 0; k < 20; ++k) {
    uint8_t junk[50];
    for (auto& b : junk) b = static_cast<uint8_t>(rng.next_u64());
    const ssize_t w = ::write(fd, junk, sizeof junk);
    if (w > 0) garbage_to_pico += w;
    ASSERT_TRUE(l.run_for(0.05, 5.0));
  }
  ::close(fd);
  const int64_t window_start = monotonic_us();
  const std::size_t odo0 = l.odo.size();
  ASSERT_TRUE(l.run_for(1.5, 10.0));
  const double rate = static_cast<double>(l.odo.size() - odo0) /
                      (static_cast<double>(l.odo.back().rx_us - window_start) * 1e-6);
  const double wz = mean(l.vel, window_start, &Sample::b);

  rig.emu->signal(SIGUSR1);
  ASSERT_TRUE(rig.emu->wait_for([](const std::string&, const std::string& e) { return e.find("counters:") != std::string::npos; }, 5.0));
  const long long injected = counter_value(rig.emu->err(), "mbot_firmware_emu counters:", "garbage_injected");
  const long long emu_discarded = counter_value(rig.emu->err(), "mbot_firmware_emu counters:", "bytes_discarded");
  // Everything injected before that report precedes these frames on the line.
  const std::size_t n = l.odo.size();
  ASSERT_TRUE(l.run_until([&] { return l.odo.size() > n + 100; }, 10.0));
  rig.bridge->signal(SIGUSR1);
  ASSERT_TRUE(rig.bridge->wait_for([](const std::string&, const std::string& e) { return e.find("counters:") != std::string::npos; }, 5.0));
  const std::string& be = rig.bridge->err();
  const long long discarded = counter_value(be, "mbot_lcm_serial counters:", "bytes_discarded");
  const long long frames_in = counter_value(be, "mbot_lcm_serial counters:", "frames_in");
  std::printf("[ figures ] Pico->host: %lld garbage bytes injected, bridge discarded %lld bytes "
              "(bad_version %lld, bad_header_checksum %lld, bad_payload_checksum %lld, oversize %lld), %lld frames "
              "published, MBOT_ODOMETRY at %.1f Hz, wz %.3f rad/s; host->Pico: %lld garbage bytes written, emulator "
              "discarded %lld\n",
              injected, discarded, counter_value(be, "counters:", "bad_version"),
              counter_value(be, "counters:", "bad_header_checksum"), counter_value(be, "counters:", "bad_payload_checksum"),
              counter_value(be, "counters:", "oversize_length"), frames_in, rate, wz, static_cast<long long>(garbage_to_pico),
              emu_discarded);
  EXPECT_GT(injected, 1000);
  EXPECT_GE(discarded, injected);
  EXPECT_GT(rate, 0.0);
  if (botlab::testing::assert_rates()) {
    EXPECT_GT(rate, 180.0);
  }
  EXPECT_NEAR(wz, 0.5, 0.05 * 0.5);
  EXPECT_GT(garbage_to_pico, 0);
  EXPECT_GE(emu_discarded, garbage_to_pico / 2);
}

TEST(SerialIntegration, BridgeReopensTheDeviceAfterUnplug) {
  const std::string link = "/tmp/botlab_fw_test_mbot_lcm_" + std::to_string(::getpid());
  ::unlink(link.c_str());
  ChildProcess bridge(kBin + "/mbot_lcm_serial", {"--device", link, "--lcm-url", url(7703)});
  ASSERT_TRUE(bridge.started());
  ASSERT_TRUE(bridge.wait_for([](const std::string&, const std::string& e) { return e.find("retrying") != std::string::npos; }, 5.0));
  Listener l(url(7703));
  for (int round = 0; round < 2; ++round) {
    ChildProcess emu(kBin + "/mbot_firmware_emu", {"--symlink", link});
    ASSERT_FALSE(pty_of(emu).empty());
    const std::size_t n = l.odo.size();
    EXPECT_TRUE(l.run_until([&] { return l.odo.size() > n + 50; }, 5.0)) << "round " << round << "\n" << bridge.err();
    emu.stop();  // unplug
  }
  bridge.signal(SIGUSR1);
  ASSERT_TRUE(bridge.wait_for([](const std::string&, const std::string& e) { return e.find("counters:") != std::string::npos; }, 5.0));
  EXPECT_GE(counter_value(bridge.err(), "mbot_lcm_serial counters:", "opens"), 2);
  EXPECT_GE(counter_value(bridge.err(), "mbot_lcm_serial counters:", "read_errors"), 1);
  ::unlink(link.c_str());
}
