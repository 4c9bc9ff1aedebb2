#include <gtest/gtest.h>

#include "viewer/bridge_protocol.hpp"

using namespace botlab::viewer;
using nlohmann::json;

TEST(BridgeProtocol, ParsesIntegerTypesOfTheDescription) {
  const auto r = parse_bridge_message(R"({"type": 0, "channel": "SLAM_POSE", "dtype": "pose2D_t", "as_bytes": true})");
  ASSERT_TRUE(r.message) << r.error;
  EXPECT_EQ(r.style, TypeStyle::kInteger);
  EXPECT_EQ(r.message->type, BridgeType::kRequest);
  EXPECT_EQ(r.message->channel, "SLAM_POSE");
  EXPECT_EQ(r.message->dtype, "pose2D_t");
  EXPECT_TRUE(r.message->as_bytes);
  EXPECT_EQ(parse_bridge_message(R"({"type": 3, "channel": "LIDAR"})").message->type, BridgeType::kSubscribe);
  EXPECT_EQ(parse_bridge_message(R"({"type": 4, "channel": "LIDAR"})").message->type, BridgeType::kUnsubscribe);
}

TEST(BridgeProtocol, ParsesTypeNamesAsUpstreamClientsSendThem) {
  const auto r = parse_bridge_message(R"({"type": "publish", "channel": "MBOT_VEL_CMD", "dtype": "twist2D_t",
                                          "data": {"vx": 0.1, "vy": 0, "wz": 0}})");
  ASSERT_TRUE(r.message) << r.error;
  EXPECT_EQ(r.style, TypeStyle::kName);
  EXPECT_EQ(r.message->type, BridgeType::kPublish);
  EXPECT_DOUBLE_EQ(r.message->data["vx"].get<double>(), 0.1);
  EXPECT_EQ(parse_bridge_message(R"({"type": "REQUEST", "channel": "X"})").message->type, BridgeType::kRequest);
}

TEST(BridgeProtocol, PublishDataMayBeAJsonString) {
  const auto r = parse_bridge_message(R"({"type": 1, "channel": "C", "dtype": "pose2D_t", "data": "{\"x\": 2}"})");
  ASSERT_TRUE(r.message) << r.error;
  EXPECT_EQ(r.message->data["x"].get<int>(), 2);
}

TEST(BridgeProtocol, RejectsWhatIsMissingOrMalformed) {
  EXPECT_FALSE(parse_bridge_message("not json").message);
  EXPECT_FALSE(parse_bridge_message("[1, 2]").message);
  EXPECT_FALSE(parse_bridge_message(R"({"channel": "X"})").message);
  EXPECT_FALSE(parse_bridge_message(R"({"type": 7, "channel": "X"})").message);
  EXPECT_FALSE(parse_bridge_message(R"({"type": -99, "channel": "X"})").message);
  EXPECT_FALSE(parse_bridge_message(R"({"type": "bogus", "channel": "X"})").message);
  EXPECT_FALSE(parse_bridge_message(R"({"type": 0})").message);
  EXPECT_FALSE(parse_bridge_message(R"({"type": 1, "channel": "X", "data": {}})").message);       // no dtype
  EXPECT_FALSE(parse_bridge_message(R"({"type": 1, "channel": "X", "dtype": "pose2D_t"})").message);  // no data
  EXPECT_FALSE(parse_bridge_message(R"({"type": 1, "channel": "X", "dtype": "t", "data": "{bad"})").message);
  EXPECT_FALSE(parse_bridge_message(R"({"type": 1, "channel": "X", "dtype": "t", "data": [1]})").message);
  EXPECT_FALSE(parse_bridge_message(R"({"type": 0, "channel": 5})").message);
  EXPECT_FALSE(parse_bridge_message(R"({"type": 0, "channel": "X", "as_bytes": "yes"})").message);
  const auto r = parse_bridge_message(R"({"type": "request"})");
  EXPECT_EQ(r.style, TypeStyle::kName);  // the error is answered in the client's style
  EXPECT_FALSE(r.error.empty());
}

TEST(BridgeProtocol, EncodesInTheClientsStyle) {
  BridgeMessage m;
  m.type = BridgeType::kResponse;
  m.channel = "SLAM_POSE";
  m.dtype = "pose2D_t";
  m.data = {{"x", 1}};
  const json a = json::parse(encode_bridge_message(m, TypeStyle::kInteger));
  EXPECT_EQ(a["type"].get<int>(), 2);
  EXPECT_EQ(a["channel"], "SLAM_POSE");
  EXPECT_EQ(a["data"]["x"], 1);
  EXPECT_FALSE(a.contains("as_bytes"));
  const json b = json::parse(encode_bridge_message(m, TypeStyle::kName));
  EXPECT_EQ(b["type"], "response");
  const json e = json::parse(bridge_error("No data on channel: X", TypeStyle::kInteger));
  EXPECT_EQ(e["type"].get<int>(), -98);
  EXPECT_EQ(e["data"], "No data on channel: X");
  EXPECT_FALSE(e.contains("channel"));
  // What we encode, we parse back.
  BridgeMessage s;
  s.type = BridgeType::kSubscribe;
  s.channel = "LIDAR";
  s.as_bytes = true;
  const auto back = parse_bridge_message(encode_bridge_message(s, TypeStyle::kName));
  ASSERT_TRUE(back.message);
  EXPECT_TRUE(back.message->as_bytes);
  EXPECT_EQ(back.message->type, BridgeType::kSubscribe);
}
