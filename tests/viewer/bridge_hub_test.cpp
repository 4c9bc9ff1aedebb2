#include <gtest/gtest.h>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include "common/lcm_codec.hpp"
#include "viewer/bridge_hub.hpp"

using namespace botlab;
using namespace botlab::viewer;
using nlohmann::json;

namespace {
struct Sent {
  ClientId client;
  std::string payload;
  bool binary;
};

class Recorder : public BridgeOutput {
 public:
  void send(ClientId client, const Payload& payload, bool binary) override {
    sent.push_back({client, *payload, binary});
    buffered[client] += payload->size();
  }
  size_t buffered_bytes(ClientId client) const override {
    const auto it = buffered.find(client);
    return it == buffered.end() ? 0 : it->second;
  }
  void publish(const std::string& channel, const std::vector<uint8_t>& data) override {
    published.emplace_back(channel, data);
  }
  std::vector<Sent> take(ClientId client) {
    std::vector<Sent> out, rest;
    for (auto& s : sent) (s.client == client ? out : rest).push_back(s);
    sent = rest;
    return out;
  }
  std::vector<Sent> sent;
  std::map<ClientId, size_t> buffered;
  std::vector<std::pair<std::string, std::vector<uint8_t>>> published;
};

template <class M>
void feed(BridgeHub& hub, const std::string& channel, const M& msg, int64_t now = 0) {
  const auto b = encode_message(msg);
  hub.on_lcm(channel, b.data(), b.size(), now);
}

mbot_lcm_msgs::pose2D_t pose(float x) {
  mbot_lcm_msgs::pose2D_t p{};
  p.utime = 1;
  p.x = x;
  return p;
}

HubOptions options() {
  HubOptions o;
  o.hostname = "mbot-test";
  o.wall_clock_utime = [] { return int64_t{1700000000000000}; };
  return o;
}

std::string vel(double vx, double wz, bool names = false) {
  return json{{"type", names ? json("publish") : json(1)},
              {"channel", "MBOT_VEL_CMD"},
              {"dtype", "twist2D_t"},
              {"data", {{"vx", vx}, {"vy", 0}, {"wz", wz}}}}
      .dump();
}
}  // namespace

TEST(BridgeHub, RequestAnswersTheLatestAsJsonOrBytes) {
  Recorder out;
  BridgeHub hub(out, options());
  hub.on_open(1);
  hub.on_text(1, R"({"type": 0, "channel": "SLAM_POSE"})", 0);
  auto r = out.take(1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(json::parse(r[0].payload)["type"], -98);  // no data yet

  feed(hub, "SLAM_POSE", pose(1.0f));
  feed(hub, "SLAM_POSE", pose(2.0f));
  hub.on_text(1, R"({"type": 0, "channel": "SLAM_POSE"})", 0);
  r = out.take(1);
  ASSERT_EQ(r.size(), 1u);
  const json j = json::parse(r[0].payload);
  EXPECT_EQ(j["type"], 2);
  EXPECT_EQ(j["channel"], "SLAM_POSE");
  EXPECT_EQ(j["dtype"], "pose2D_t");
  EXPECT_FLOAT_EQ(j["data"]["x"].get<float>(), 2.0f);

  hub.on_text(1, R"({"type": "request", "channel": "SLAM_POSE", "as_bytes": true})", 0);
  r = out.take(1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].binary);
  const auto decoded = decode_message<mbot_lcm_msgs::pose2D_t>(r[0].payload.data(), static_cast<int64_t>(r[0].payload.size()));
  ASSERT_TRUE(decoded);
  EXPECT_FLOAT_EQ(decoded->x, 2.0f);
}

TEST(BridgeHub, HostnameChannelsAndErrorsInTheClientsStyle) {
  Recorder out;
  BridgeHub hub(out, options());
  feed(hub, "TRUE_POSE", pose(0));
  const uint8_t unknown[12] = {9, 9, 9, 9, 9, 9, 9, 9, 1, 2, 3, 4};
  hub.on_lcm("CUSTOM", unknown, sizeof(unknown), 0);
  hub.on_text(1, R"({"type": "request", "channel": "HOSTNAME"})", 0);
  hub.on_text(1, R"({"type": "request", "channel": "CHANNELS"})", 0);
  hub.on_text(1, R"({"type": "request", "channel": "CUSTOM"})", 0);
  hub.on_text(1, R"({"type": "request", "channel": "CUSTOM", "as_bytes": true})", 0);
  hub.on_text(1, "garbage", 0);
  const auto r = out.take(1);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(json::parse(r[0].payload)["data"], "mbot-test");
  EXPECT_EQ(json::parse(r[0].payload)["type"], "response");
  const json channels = json::parse(r[1].payload)["data"];
  ASSERT_EQ(channels.size(), 2u);
  EXPECT_EQ(channels[1]["channel"], "TRUE_POSE");
  EXPECT_EQ(channels[1]["dtype"], "pose2D_t");
  EXPECT_TRUE(channels[0]["dtype"].is_null());
  EXPECT_EQ(json::parse(r[2].payload)["type"], "error");  // unknown type: no JSON
  EXPECT_TRUE(r[3].binary);                              // but the bytes are there
  EXPECT_EQ(r[3].payload.size(), sizeof(unknown));
  EXPECT_EQ(json::parse(r[4].payload)["type"], -98);      // a frame that is not JSON: integer style
}

TEST(BridgeHub, SubscribersGetTheLatestThenEveryMessageUntilUnsubscribe) {
  Recorder out;
  BridgeHub hub(out, options());
  feed(hub, "SLAM_POSE", pose(1));
  hub.on_text(1, R"({"type": 3, "channel": "SLAM_POSE"})", 0);
  hub.on_text(2, R"({"type": 3, "channel": "SLAM_POSE", "as_bytes": true})", 0);
  hub.on_text(3, R"({"type": 3, "channel": "LIDAR"})", 0);
  feed(hub, "SLAM_POSE", pose(2));
  feed(hub, "SLAM_POSE", pose(3));
  auto a = out.take(1);
  auto b = out.take(2);
  EXPECT_TRUE(out.take(3).empty());
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_FLOAT_EQ(json::parse(a[2].payload)["data"]["x"].get<float>(), 3.0f);
  EXPECT_TRUE(b[2].binary);
  hub.on_text(1, R"({"type": 4, "channel": "SLAM_POSE"})", 0);
  feed(hub, "SLAM_POSE", pose(4));
  EXPECT_TRUE(out.take(1).empty());
  EXPECT_EQ(out.take(2).size(), 1u);
  hub.on_close(2, 0);
  feed(hub, "SLAM_POSE", pose(5));
  EXPECT_TRUE(out.take(2).empty());
}

TEST(BridgeHub, PublishEncodesTheJsonOnLcm) {
  Recorder out;
  BridgeHub hub(out, options());
  hub.on_text(1, R"({"type": 1, "channel": "PATH_REQUEST", "dtype": "planner_request_t",
                     "data": {"goal": {"x": 1.5, "y": -0.5, "theta": 0}, "require_plan": true}})",
              0);
  ASSERT_EQ(out.published.size(), 1u);
  EXPECT_EQ(out.published[0].first, "PATH_REQUEST");
  hub.on_text(1, R"({"type": 1, "channel": "X", "dtype": "nope_t", "data": {}})", 0);
  hub.on_text(1, R"({"type": 1, "channel": "X", "dtype": "pose2D_t", "data": {"x": "one"}})", 0);
  EXPECT_EQ(out.published.size(), 1u);
  const auto errors = out.take(1);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[1].payload.find("x"), std::string::npos);
  EXPECT_EQ(hub.stats().client_errors, 2);
}

TEST(BridgeHub, DeadManStopsASilentDriver) {
  Recorder out;
  BridgeHub hub(out, options());
  hub.on_text(1, vel(0.3, 0.0), 1'000'000);
  ASSERT_EQ(out.published.size(), 1u);
  EXPECT_EQ(hub.driving_clients(), 1u);
  hub.on_text(1, vel(0.3, 0.1), 1'400'000);  // keeps driving
  hub.tick(1'800'000);                        // 0.4 s after the last command: still fine
  EXPECT_EQ(out.published.size(), 2u);
  hub.tick(1'950'000);  // 0.55 s: stop
  ASSERT_EQ(out.published.size(), 3u);
  const auto stop = decode_message<mbot_lcm_msgs::twist2D_t>(out.published[2].second.data(),
                                                             static_cast<int64_t>(out.published[2].second.size()));
  ASSERT_TRUE(stop);
  EXPECT_EQ(out.published[2].first, "MBOT_VEL_CMD");
  EXPECT_EQ(stop->vx, 0.0f);
  EXPECT_EQ(stop->wz, 0.0f);
  EXPECT_EQ(stop->utime, 1700000000000000);
  hub.tick(5'000'000);  // once only
  EXPECT_EQ(out.published.size(), 3u);
  EXPECT_EQ(hub.stats().deadman_stops, 1);
}

TEST(BridgeHub, DeadManStopsWhenTheDriverDisconnectsButNotAfterAnOwnStop) {
  Recorder out;
  BridgeHub hub(out, options());
  hub.on_text(1, vel(0.2, 0), 0);
  hub.on_close(1, 100'000);
  ASSERT_EQ(out.published.size(), 2u);  // the command, then the stop at once
  EXPECT_EQ(hub.stats().deadman_stops, 1);

  hub.on_text(2, vel(0.2, 0, true), 0);
  hub.on_text(2, vel(0, 0, true), 100'000);  // the page stopped by itself
  hub.on_close(2, 200'000);
  hub.tick(10'000'000);
  EXPECT_EQ(out.published.size(), 4u);
  EXPECT_EQ(hub.stats().deadman_stops, 1);
  EXPECT_EQ(hub.driving_clients(), 0u);
}

TEST(BridgeHub, MapTilesKeyframeThenDiffsAndSlowClientsCatchUp) {
  Recorder out;
  HubOptions o = options();
  o.tile_size = 16;
  o.max_buffered_bytes = 100'000;
  BridgeHub hub(out, o);
  mbot_lcm_msgs::occupancy_grid_t g{};
  g.width = 64;
  g.height = 64;
  g.meters_per_cell = 0.05f;
  g.num_cells = 64 * 64;
  g.cells.assign(64 * 64, 0);
  g.cells[0] = 100;
  feed(hub, "SLAM_MAP", g);
  hub.on_text(1, R"({"type": 3, "channel": "BOTLAB_MAP_TILES", "as_bytes": true})", 0);
  auto r = out.take(1);
  ASSERT_EQ(r.size(), 1u);
  auto key = decode_tile_frame(r[0].payload);
  ASSERT_TRUE(key);
  EXPECT_TRUE(key->keyframe);
  EXPECT_EQ(key->tiles.size(), 1u);

  g.cells[64 * 40 + 40] = -50;
  feed(hub, "SLAM_MAP", g);
  r = out.take(1);
  ASSERT_EQ(r.size(), 1u);
  auto diff = decode_tile_frame(r[0].payload);
  ASSERT_TRUE(diff);
  EXPECT_FALSE(diff->keyframe);
  ASSERT_EQ(diff->tiles.size(), 1u);
  EXPECT_EQ(diff->tiles[0].tx, 2);

  // A flood while the client does not read: nothing more is queued once its buffer is full,
  // and when it has caught up it gets a keyframe, not the diffs it missed.
  out.buffered[1] = 200'000;
  for (int i = 0; i < 50; ++i) {
    g.cells[static_cast<size_t>(i)] = static_cast<int8_t>(i);
    feed(hub, "SLAM_MAP", g);
  }
  EXPECT_TRUE(out.take(1).empty());
  EXPECT_EQ(hub.stats().dropped, 50);
  out.buffered[1] = 0;
  g.cells[100] = 1;
  feed(hub, "SLAM_MAP", g);
  r = out.take(1);
  ASSERT_EQ(r.size(), 1u);
  key = decode_tile_frame(r[0].payload);
  ASSERT_TRUE(key);
  EXPECT_TRUE(key->keyframe);
  mbot_lcm_msgs::occupancy_grid_t client{};
  ASSERT_TRUE(apply_tile_frame(*key, client));
  EXPECT_EQ(client.cells, g.cells);
}

TEST(BridgeHub, JsonOfAMessageIsBuiltOnceForManySubscribers) {
  Recorder out;
  BridgeHub hub(out, options());
  for (ClientId c = 1; c <= 20; ++c) hub.on_text(c, R"({"type": 3, "channel": "LIDAR"})", 0);
  mbot_lcm_msgs::lidar_t scan{};
  scan.num_ranges = 2;
  scan.ranges = {1, 2};
  scan.thetas = {0, 1};
  scan.times = {0, 0};
  scan.intensities = {0, 0};
  feed(hub, "LIDAR", scan);
  EXPECT_EQ(out.sent.size(), 20u);
  EXPECT_EQ(hub.stats().clients, 20u);
  for (const auto& s : out.sent) EXPECT_EQ(s.payload, out.sent[0].payload);
}
