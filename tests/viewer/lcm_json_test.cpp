#include <gtest/gtest.h>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/mbot_motor_vel_t.hpp>
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/particles_t.hpp>
#include <mbot_lcm_msgs/path2D_t.hpp>
#include <mbot_lcm_msgs/planner_request_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include <cmath>

#include "common/lcm_codec.hpp"
#include "viewer/lcm_json.hpp"

using namespace botlab;
using namespace botlab::viewer;
using nlohmann::json;

namespace {
template <class M>
json to_json(const M& msg) {
  const auto bytes = encode_message(msg);
  const LcmTypeInfo* t = LcmTypeRegistry::mbot().find_by_fingerprint(bytes.data(), bytes.size());
  EXPECT_NE(t, nullptr);
  if (!t) return {};
  auto j = t->to_json(bytes.data(), bytes.size());
  EXPECT_TRUE(j.has_value());
  return j.value_or(json());
}
template <class M>
std::optional<M> from_json(const char* type, const json& j, std::string* error = nullptr) {
  const LcmTypeInfo* t = LcmTypeRegistry::mbot().find(type);
  EXPECT_NE(t, nullptr) << type;
  if (!t) return std::nullopt;
  const auto bytes = t->from_json(j, 1234, error);
  if (!bytes) return std::nullopt;
  return decode_message<M>(bytes->data(), static_cast<int64_t>(bytes->size()));
}
}  // namespace

TEST(LcmJson, KnowsEveryMbotTypeByNameWithOrWithoutPackage) {
  const auto& reg = LcmTypeRegistry::mbot();
  EXPECT_EQ(reg.types().size(), 26u);
  ASSERT_NE(reg.find("pose2D_t"), nullptr);
  EXPECT_EQ(reg.find("mbot_lcm_msgs.pose2D_t"), reg.find("pose2D_t"));
  EXPECT_EQ(reg.find("pose2D_t")->fingerprint, static_cast<uint64_t>(mbot_lcm_msgs::pose2D_t::getHash()));
  EXPECT_EQ(reg.find("nope_t"), nullptr);
  EXPECT_EQ(reg.find("other_pkg.pose2D_t"), nullptr);
  const uint8_t junk[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(reg.find_by_fingerprint(junk, 8), nullptr);
  EXPECT_EQ(reg.find_by_fingerprint(junk, 4), nullptr);
}

TEST(LcmJson, PoseToJsonHasEveryField) {
  mbot_lcm_msgs::pose2D_t p{};
  p.utime = 1700000000000000;
  p.x = 1.5f;
  p.y = -2.25f;
  p.theta = 0.5f;
  const json j = to_json(p);
  EXPECT_EQ(j["utime"].get<int64_t>(), 1700000000000000);
  EXPECT_FLOAT_EQ(j["x"].get<float>(), 1.5f);
  EXPECT_FLOAT_EQ(j["y"].get<float>(), -2.25f);
  EXPECT_FLOAT_EQ(j["theta"].get<float>(), 0.5f);
  EXPECT_EQ(j.size(), 4u);
}

TEST(LcmJson, NestedArraysAndFixedArraysRoundTrip) {
  mbot_lcm_msgs::particles_t ps{};
  ps.utime = 5;
  for (int i = 0; i < 3; ++i) {
    mbot_lcm_msgs::particle_t p{};
    p.pose.x = static_cast<float>(i);
    p.parent_pose.y = static_cast<float>(-i);
    p.weight = 0.25 * i;
    ps.particles.push_back(p);
  }
  ps.num_particles = 3;
  const json j = to_json(ps);
  ASSERT_EQ(j["particles"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["particles"][2]["weight"].get<double>(), 0.5);
  EXPECT_FLOAT_EQ(j["particles"][1]["pose"]["x"].get<float>(), 1.0f);
  const auto back = from_json<mbot_lcm_msgs::particles_t>("particles_t", j);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->num_particles, 3);
  EXPECT_FLOAT_EQ(back->particles[2].parent_pose.y, -2.0f);

  mbot_lcm_msgs::mbot_motor_vel_t v{};
  v.utime = 9;
  v.velocity[0] = 1;
  v.velocity[1] = -1;
  const json jv = to_json(v);
  ASSERT_TRUE(jv["velocity"].is_array());
  EXPECT_EQ(jv["velocity"].size(), 3u);
  const auto vb = from_json<mbot_lcm_msgs::mbot_motor_vel_t>("mbot_motor_vel_t", jv);
  ASSERT_TRUE(vb);
  EXPECT_FLOAT_EQ(vb->velocity[1], -1.0f);
}

TEST(LcmJson, GridCellsAreBase64BothWays) {
  mbot_lcm_msgs::occupancy_grid_t g{};
  g.width = 3;
  g.height = 2;
  g.meters_per_cell = 0.05f;
  g.cells = {-127, 0, 127, 5, -5, 1};
  g.num_cells = 6;
  const json j = to_json(g);
  ASSERT_TRUE(j["cells"].is_string());
  const auto back = from_json<mbot_lcm_msgs::occupancy_grid_t>("occupancy_grid_t", j);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->cells, g.cells);
  json arr = j;
  arr["cells"] = json::array({1, 2, 3});
  arr.erase("num_cells");
  const auto from_array = from_json<mbot_lcm_msgs::occupancy_grid_t>("occupancy_grid_t", arr);
  ASSERT_TRUE(from_array);
  EXPECT_EQ(from_array->num_cells, 3);
}

TEST(LcmJson, PublishFillsCountsUtimeAndMissingFields) {
  const auto path = from_json<mbot_lcm_msgs::path2D_t>(
      "path2D_t", json::parse(R"({"path": [{"x": 1, "y": 2}, {"x": 3, "y": 4, "theta": 0.5}]})"));
  ASSERT_TRUE(path);
  EXPECT_EQ(path->path_length, 2);
  EXPECT_EQ(path->utime, 1234);  // missing utime = now
  EXPECT_FLOAT_EQ(path->path[1].theta, 0.5f);

  const auto req = from_json<mbot_lcm_msgs::planner_request_t>(
      "planner_request_t", json::parse(R"({"utime": 7, "goal": {"x": 1.25, "y": -0.5}, "require_plan": true})"));
  ASSERT_TRUE(req);
  EXPECT_EQ(req->utime, 7);
  EXPECT_EQ(req->require_plan, 1);
  EXPECT_FLOAT_EQ(req->goal.x, 1.25f);

  const auto scan = from_json<mbot_lcm_msgs::lidar_t>("lidar_t", json::parse(R"({"ranges": [1, 2], "thetas": [0, 1]})"));
  ASSERT_TRUE(scan);
  EXPECT_EQ(scan->num_ranges, 2);
  EXPECT_EQ(scan->times.size(), 2u);
  EXPECT_EQ(scan->intensities.size(), 2u);
}

TEST(LcmJson, BadDataIsAnErrorNamingTheField) {
  std::string error;
  EXPECT_FALSE(from_json<mbot_lcm_msgs::twist2D_t>("twist2D_t", json::parse(R"({"vx": "fast"})"), &error));
  EXPECT_NE(error.find("vx"), std::string::npos) << error;
  EXPECT_FALSE(from_json<mbot_lcm_msgs::path2D_t>("path2D_t", json::parse(R"({"path": [{"x": [1]}]})"), &error));
  EXPECT_NE(error.find("path[0].x"), std::string::npos) << error;
  EXPECT_FALSE(from_json<mbot_lcm_msgs::lidar_t>("lidar_t", json::parse(R"({"ranges": [1, 2], "thetas": [0]})"), &error));
  EXPECT_FALSE(from_json<mbot_lcm_msgs::mbot_motor_vel_t>("mbot_motor_vel_t", json::parse(R"({"velocity": [1, 2]})"), &error));
  EXPECT_FALSE(from_json<mbot_lcm_msgs::twist2D_t>("twist2D_t", json::array(), &error));
  EXPECT_FALSE(from_json<mbot_lcm_msgs::planner_request_t>("planner_request_t", json::parse(R"({"require_plan": 300})"), &error));
  EXPECT_FALSE(from_json<mbot_lcm_msgs::occupancy_grid_t>("occupancy_grid_t", json::parse(R"({"cells": "!!"})"), &error));
}

TEST(LcmJson, TruncatedBytesDoNotDecodeAndNanBecomesNull) {
  mbot_lcm_msgs::lidar_t scan{};
  scan.num_ranges = 2;
  scan.ranges = {NAN, 1.0f};
  scan.thetas = {0, 1};
  scan.times = {0, 0};
  scan.intensities = {0, 0};
  const json j = to_json(scan);
  EXPECT_TRUE(j["ranges"][0].is_null());
  auto bytes = encode_message(scan);
  bytes.resize(bytes.size() - 3);
  const LcmTypeInfo* t = LcmTypeRegistry::mbot().find("lidar_t");
  EXPECT_FALSE(t->to_json(bytes.data(), bytes.size()).has_value());
}

TEST(Base64, RoundTripsEveryLength) {
  for (size_t n = 0; n < 10; ++n) {
    std::vector<uint8_t> data;
    for (size_t i = 0; i < n; ++i) data.push_back(static_cast<uint8_t>(i * 37 + 200));
    const std::string text = base64_encode(data.data(), data.size());
    EXPECT_EQ(text.size() % 4, 0u);
    const auto back = base64_decode(text);
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, data);
  }
  const uint8_t man[3] = {'M', 'a', 'n'};
  EXPECT_EQ(base64_encode(man, 3), "TWFu");
  EXPECT_FALSE(base64_decode("ab$d"));
}
