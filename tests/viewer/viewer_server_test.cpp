// botlab_viewer as a process, through a WebSocket client written from the protocol's description
// (docs/protocol.md): request, subscribe, publish, and the dead man. No browser.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include <atomic>
#include <chrono>
#include <vector>

#include "common/lcm_codec.hpp"
#include "viewer/web_server.hpp"
#include "viewer_rig.hpp"

using namespace botlab;
using namespace botlab::testing;
using botlab::viewer::WebSocketClient;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {
struct VelLog {
  std::vector<std::pair<Clock::time_point, mbot_lcm_msgs::twist2D_t>> cmds;
  void attach(LcmBus& bus) {
    bus.subscribe<mbot_lcm_msgs::twist2D_t>("MBOT_VEL_CMD", [this](const mbot_lcm_msgs::twist2D_t& t) {
      cmds.emplace_back(Clock::now(), t);
    });
  }
  bool has(const std::function<bool(const mbot_lcm_msgs::twist2D_t&)>& pred, size_t from = 0) const {
    for (size_t i = from; i < cmds.size(); ++i) {
      if (pred(cmds[i].second)) return true;
    }
    return false;
  }
};

std::string publish_vel(double vx) {
  return json{{"type", 1}, {"channel", "MBOT_VEL_CMD"}, {"dtype", "twist2D_t"}, {"data", {{"vx", vx}, {"vy", 0}, {"wz", 0}}}}
      .dump();
}

// One HTTP/1.0 GET on a raw socket: the status line and headers, then the body.
std::string http_get(int port, const std::string& path) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return "";
  timeval tv{10, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string out;
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0) {
    const std::string req = "GET " + path + " HTTP/1.0\r\nHost: localhost\r\n\r\n";
    if (send(fd, req.data(), req.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(req.size())) {
      char buf[8192];
      ssize_t n;
      while ((n = recv(fd, buf, sizeof(buf), 0)) > 0) out.append(buf, static_cast<size_t>(n));
    }
  }
  close(fd);
  return out;
}

mbot_lcm_msgs::lidar_t scan(int n) {
  mbot_lcm_msgs::lidar_t s{};
  s.utime = 77;
  s.num_ranges = n;
  for (int i = 0; i < n; ++i) {
    s.ranges.push_back(1.0f + 0.01f * static_cast<float>(i));
    s.thetas.push_back(0.1f * static_cast<float>(i));
    s.times.push_back(i);
    s.intensities.push_back(0);
  }
  return s;
}
}  // namespace

TEST(ViewerServer, ServesThePageAndItsScriptsAndManyClients) {
  ViewerRig rig(0);
  ASSERT_TRUE(rig.up()) << rig.log();
  const std::string page = http_get(rig.port(), "/");
  EXPECT_EQ(page.rfind("HTTP/1.1 200", 0), 0u) << page.substr(0, 200);
  EXPECT_NE(page.find("<canvas"), std::string::npos);
  const std::string script = http_get(rig.port(), "/viewer.js?v=1");
  EXPECT_EQ(script.rfind("HTTP/1.1 200", 0), 0u);
  EXPECT_NE(script.find("text/javascript"), std::string::npos);
  EXPECT_EQ(http_get(rig.port(), "/nothing.js").rfind("HTTP/1.1 404", 0), 0u);
  EXPECT_EQ(http_get(rig.port(), "/../CMakeLists.txt").rfind("HTTP/1.1 404", 0), 0u);  // stays in the web root
  WebSocketClient ws;  // also: many clients at once
  WebSocketClient ws2;
  ASSERT_TRUE(ws.connect("127.0.0.1", static_cast<uint16_t>(rig.port()), 10));
  ASSERT_TRUE(ws2.connect("127.0.0.1", static_cast<uint16_t>(rig.port()), 10));
  ASSERT_TRUE(ws.send_text(R"({"type": 0, "channel": "HOSTNAME"})"));
  WebSocketClient::Frame f;
  ASSERT_TRUE(ws.receive(f, 10));
  EXPECT_EQ(json::parse(f.payload)["type"], 2);
  ws.close();
  ws2.close();
  EXPECT_EQ(rig.stop(), 0) << "viewer did not exit cleanly on SIGTERM:\n" << rig.log();
}

TEST(ViewerServer, ProtocolClientRequestsSubscribesAndPublishes) {
  ViewerRig rig(1);
  ASSERT_TRUE(rig.up()) << rig.log();
  VelLog vel;
  vel.attach(rig.bus());
  mbot_lcm_msgs::pose2D_t pose{};
  pose.utime = 5;
  pose.x = 1.25f;
  pose.y = -0.5f;
  pose.theta = 0.75f;

  WebSocketClient ws;
  ASSERT_TRUE(ws.connect("127.0.0.1", static_cast<uint16_t>(rig.port()), 10));
  // REQUEST the latest SLAM_POSE: published until the viewer has one (UDP may be slow to start).
  json reply;
  ASSERT_TRUE(rig.pump_until(
      [&] {
        WebSocketClient::Frame f;
        if (!ws.send_text(R"({"type": 0, "channel": "SLAM_POSE", "dtype": "pose2D_t"})") || !ws.receive(f, 2)) return false;
        reply = json::parse(f.payload);
        return reply["type"] == 2;
      },
      20, [&] { rig.bus().publish("SLAM_POSE", pose); }));
  EXPECT_EQ(reply["channel"], "SLAM_POSE");
  EXPECT_FLOAT_EQ(reply["data"]["x"].get<float>(), 1.25f);
  EXPECT_FLOAT_EQ(reply["data"]["theta"].get<float>(), 0.75f);

  // SUBSCRIBE to LIDAR as JSON, and as bytes on a second connection.
  WebSocketClient raw;
  ASSERT_TRUE(raw.connect("127.0.0.1", static_cast<uint16_t>(rig.port()), 10));
  ASSERT_TRUE(ws.send_text(R"({"type": 3, "channel": "LIDAR"})"));
  ASSERT_TRUE(raw.send_text(R"({"type": 3, "channel": "LIDAR", "as_bytes": true})"));
  json scan_json;
  std::string scan_bytes;
  ASSERT_TRUE(rig.pump_until(
      [&] {
        WebSocketClient::Frame f;
        while (scan_json.is_null() && ws.receive(f, 0.01)) {
          const json j = json::parse(f.payload);
          if (j["type"] == 2 && j["channel"] == "LIDAR") scan_json = j;
        }
        while (scan_bytes.empty() && raw.receive(f, 0.01)) {
          if (f.binary) scan_bytes = f.payload;
        }
        return !scan_json.is_null() && !scan_bytes.empty();
      },
      20, [&] { rig.bus().publish("LIDAR", scan(50)); }));
  EXPECT_EQ(scan_json["dtype"], "lidar_t");
  EXPECT_EQ(scan_json["data"]["num_ranges"], 50);
  EXPECT_EQ(scan_json["data"]["ranges"].size(), 50u);
  const auto decoded = decode_message<mbot_lcm_msgs::lidar_t>(scan_bytes.data(), static_cast<int64_t>(scan_bytes.size()));
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->num_ranges, 50);

  // PUBLISH MBOT_VEL_CMD: seen on LCM.
  ASSERT_TRUE(ws.send_text(publish_vel(0.123)));
  ASSERT_TRUE(rig.pump_until([&] { return vel.has([](const auto& t) { return std::abs(t.vx - 0.123f) < 1e-6f; }); }, 10));
  ASSERT_TRUE(ws.send_text(publish_vel(0)));
}

TEST(ViewerServer, DeadManStopsAClientThatFallsSilent) {
  ViewerRig rig(2);
  ASSERT_TRUE(rig.up()) << rig.log();
  VelLog vel;
  vel.attach(rig.bus());
  WebSocketClient ws;
  ASSERT_TRUE(ws.connect("127.0.0.1", static_cast<uint16_t>(rig.port()), 10));
  ASSERT_TRUE(ws.send_text(publish_vel(0.3)));
  ASSERT_TRUE(rig.pump_until([&] { return vel.has([](const auto& t) { return t.vx > 0.29f; }); }, 10));
  const auto moving_at = vel.cmds.back().first;
  const size_t after = vel.cmds.size();
  // The client stays connected but sends nothing more: a zero command must follow.
  ASSERT_TRUE(rig.pump_until([&] { return vel.has([](const auto& t) { return t.vx == 0 && t.wz == 0; }, after); }, 10))
      << "no stop after the client fell silent";
  size_t stop_index = after;
  while (vel.cmds[stop_index].second.vx != 0) ++stop_index;
  // Not at once: the client had the timeout (0.5 s) to send its next command.
  EXPECT_GE(std::chrono::duration<double>(vel.cmds[stop_index].first - moving_at).count(), 0.4);
  EXPECT_TRUE(ws.is_open());
}

TEST(ViewerServer, DeadManStopsAtOnceWhenADrivingClientDisconnects) {
  ViewerRig rig(3, {"--deadman_timeout_s", "30"});  // long timeout: only the close can stop it
  ASSERT_TRUE(rig.up()) << rig.log();
  VelLog vel;
  vel.attach(rig.bus());
  {
    WebSocketClient ws;
    ASSERT_TRUE(ws.connect("127.0.0.1", static_cast<uint16_t>(rig.port()), 10));
    ASSERT_TRUE(ws.send_text(publish_vel(0.2)));
    ASSERT_TRUE(rig.pump_until([&] { return vel.has([](const auto& t) { return t.vx > 0.19f; }); }, 10));
  }  // connection closed
  const size_t after = vel.cmds.size();
  EXPECT_TRUE(rig.pump_until([&] { return vel.has([](const auto& t) { return t.vx == 0; }, after); }, 10));
}

TEST(ViewerServer, BadRequestsGetErrorsAndTheServerGoesOn) {
  ViewerRig rig(4);
  ASSERT_TRUE(rig.up()) << rig.log();
  WebSocketClient ws;
  ASSERT_TRUE(ws.connect("127.0.0.1", static_cast<uint16_t>(rig.port()), 10));
  for (const char* bad : {"{", R"({"type": 0})", R"({"type": 1, "channel": "X", "dtype": "nope_t", "data": {}})",
                          R"({"type": "request", "channel": "NOTHING_HERE"})"}) {
    ASSERT_TRUE(ws.send_text(bad));
    WebSocketClient::Frame f;
    ASSERT_TRUE(ws.receive(f, 10)) << bad;
    const json j = json::parse(f.payload);
    EXPECT_TRUE(j["type"] == -98 || j["type"] == "error") << bad << " -> " << f.payload;
  }
  ASSERT_TRUE(ws.send_text(R"({"type": 0, "channel": "HOSTNAME"})"));
  WebSocketClient::Frame f;
  ASSERT_TRUE(ws.receive(f, 10));
  EXPECT_EQ(json::parse(f.payload)["type"], 2);
}

TEST(ViewerServer, PythonClientOfTheProtocolRequestsSubscribesAndPublishes) {
  // Debian's python3 with python3-websockets (scripts/setup.sh installs both).
  const std::string python = "/usr/bin/python3";
  ASSERT_EQ(std::system((python + " -c 'import websockets' 2>/dev/null").c_str()), 0)
      << "python3-websockets is missing: run scripts/setup.sh";
  ViewerRig rig(5);
  ASSERT_TRUE(rig.up()) << rig.log();
  VelLog vel;
  vel.attach(rig.bus());
  const std::string out = "/tmp/botlab_viewer_pyclient_" + std::to_string(getpid()) + ".txt";
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
    }
    const std::string script = std::string(BOTLAB_REPO_DIR) + "/tests/viewer/bridge_client.py";
    const std::string port = std::to_string(rig.port());
    execl(python.c_str(), python.c_str(), script.c_str(), port.c_str(), "20", static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(pid, 0);
  mbot_lcm_msgs::pose2D_t pose{};
  pose.utime = 9;
  pose.x = 1.5f;
  pose.y = 2.5f;
  pose.theta = -1.0f;
  int status = -1;
  auto last = Clock::now() - std::chrono::seconds(1);
  const bool exited = rig.pump_until(
      [&] {
        int st = 0;
        if (waitpid(pid, &st, WNOHANG) != pid) return false;
        status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
        return true;
      },
      40, [&] {
        if (Clock::now() - last < std::chrono::milliseconds(50)) return;
        last = Clock::now();
        rig.bus().publish("SLAM_POSE", pose);
        rig.bus().publish("LIDAR", scan(30));
      });
  if (!exited) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  std::remove(out.c_str());
  ASSERT_TRUE(exited) << "the client did not finish: " << text;
  ASSERT_EQ(status, 0) << text;
  const json seen = json::parse(text.substr(0, text.find('\n')), nullptr, false);
  ASSERT_FALSE(seen.is_discarded()) << text;
  EXPECT_FLOAT_EQ(seen["pose"][0].get<float>(), 1.5f);
  EXPECT_FLOAT_EQ(seen["pose_bytes_x"].get<float>(), 1.5f);
  EXPECT_EQ(seen["lidar_rays"], 30);
  EXPECT_TRUE(rig.pump_until([&] { return vel.has([](const auto& t) { return std::abs(t.vx - 0.321f) < 1e-6f; }); }, 10))
      << "the client's MBOT_VEL_CMD did not reach LCM";
}
