// mbot_vision as a process: end to end on the simulator's CAMERA_FRAME (mbot_sim --camera in the
// cone arena), and bad frames (corrupt JPEG, wrong size) are logged and skipped while the process
// goes on.
#include <gtest/gtest.h>

#include <botlab_msgs/camera_frame_t.hpp>
#include <botlab_msgs/vision_cone_array_t.hpp>
#include <mbot_lcm_msgs/mbot_apriltag_array_t.hpp>
#include <mbot_lcm_msgs/mbot_cone_array_t.hpp>

#include <map>
#include <optional>
#include <set>

#include "common/channels.hpp"
#include "common/lcm_bus.hpp"
#include "sim/camera_renderer.hpp"
#include "sim/camera_stream.hpp"
#include "support/process_helpers.hpp"
#include "vision/frame_codec.hpp"
#include "vision/object_classes.hpp"

namespace botlab {
namespace {

using testing::ChildProcess;

TEST(VisionProcess, ConesAndTagsFromTheSimulatorsCamera) {
  const std::string url = "udpm://239.255.76.67:8131?ttl=0";
  LcmBus bus(url);
  std::optional<botlab_msgs::vision_cone_array_t> cones;
  std::optional<mbot_lcm_msgs::mbot_cone_array_t> upstream;
  std::optional<mbot_lcm_msgs::mbot_apriltag_array_t> tags;
  bus.subscribe<botlab_msgs::vision_cone_array_t>(channels::kVisionCones, [&](const auto& m) {
    if (!cones || m.num_cones >= cones->num_cones) cones = m;
  });
  bus.subscribe<mbot_lcm_msgs::mbot_cone_array_t>(channels::kConeArray, [&](const auto& m) {
    if (!upstream || m.array_size >= upstream->array_size) upstream = m;
  });
  bus.subscribe<mbot_lcm_msgs::mbot_apriltag_array_t>(channels::kAprilTagArray, [&](const auto& m) {
    if (!tags || m.array_size >= tags->array_size) tags = m;
  });
  ChildProcess vision(BOTLAB_BIN_DIR "/mbot_vision", {"--lcm-url", url, "--duration", "60"});
  ChildProcess sim(BOTLAB_BIN_DIR "/mbot_sim", {"--lcm-url", url, "--camera", "--duration", "60", "--sim.world",
                                                std::string(BOTLAB_REPO_DIR) + "/sim/worlds/cone_arena.world"});
  ASSERT_TRUE(vision.started() && sim.started());
  // Five cones and two blocks stand in the arena; the robot stands still at the origin.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(45);
  while (std::chrono::steady_clock::now() < deadline && !(cones && cones->num_cones >= 5 && tags && tags->array_size >= 2))
    bus.handle_timeout(100);
  vision.stop();
  sim.stop();
  ASSERT_TRUE(cones) << "no VISION_CONES: " << vision.err();
  const std::map<std::string, std::pair<double, double>> truth = {{"red_cone", {0.6, 0.0}},    {"blue_cone", {1.0, 0.25}},
                                                                  {"yellow_cone", {1.3, -0.35}}, {"green_cone", {1.6, 0.45}},
                                                                  {"pink_cone", {0.8, -0.12}}};
  ASSERT_EQ(cones->num_cones, 5);
  for (const auto& c : cones->cones) {
    ASSERT_TRUE(truth.count(c.name)) << c.name;
    const auto [x, y] = truth.at(c.name);
    const double range = std::hypot(x - 0.09, y);
    EXPECT_LT(std::hypot(c.robot[0] - x, c.robot[1] - y), 0.05 * range) << c.name << " at " << c.robot[0] << ", " << c.robot[1];
    EXPECT_FALSE(c.has_map);  // no SLAM_POSE here
  }
  ASSERT_TRUE(upstream);
  ASSERT_EQ(upstream->array_size, 5);
  for (const auto& c : upstream->detections) {
    if (c.name != "red_cone") continue;
    // Camera frame in mm: straight ahead (x ~ 0), about 0.51 m forward along the tilted axis.
    EXPECT_NEAR(c.pose.x, 0.0, 15.0);
    EXPECT_NEAR(c.pose.z, 0.51 * 1000 * std::cos(10.0 * M_PI / 180.0) + 0.1 * 1000 * std::sin(10.0 * M_PI / 180.0), 30.0);
  }
  ASSERT_TRUE(tags);
  // Both blocks; a block turned to the camera may show its tag on two sides.
  std::set<int> ids;
  for (const auto& t : tags->detections) ids.insert(t.tag_id);
  EXPECT_EQ(ids, (std::set<int>{3, 12}));
}

TEST(VisionProcess, BadFramesAreSkippedWithAClearErrorAndTheProcessGoesOn) {
  const std::string url = "udpm://239.255.76.67:8132?ttl=0";
  LcmBus bus(url);
  std::map<int64_t, int> answered;  // frame utime -> cones
  bus.subscribe<mbot_lcm_msgs::mbot_cone_array_t>(channels::kConeArray,
                                                  [&](const auto& m) { answered[m.utime] = m.array_size; });
  ChildProcess vision(BOTLAB_BIN_DIR "/mbot_vision", {"--lcm-url", url, "--duration", "60"});
  ASSERT_TRUE(vision.started());
  const vision::PinholeCamera cam = vision::default_camera();
  sim::SceneObjects objects;
  objects.cones.push_back(sim::Cone{0.8, 0.0, 4});
  const sim::World world = sim::World::from_segments({sim::Segment{{3, -2}, {3, 2}}});
  const sim::RenderedFrame f = sim::CameraRenderer(cam).render(world, objects, Pose2D{});
  auto frame = [&](int64_t utime) { return sim::to_camera_frame(f, cam.intrinsics(), utime, 90); };
  // Until the process answers (it has subscribed), then the bad frames, then a good one.
  int64_t utime = 1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (answered.empty() && std::chrono::steady_clock::now() < deadline) {
    bus.publish(channels::kCameraFrame, frame(utime++));
    bus.handle_timeout(100);
  }
  ASSERT_FALSE(answered.empty()) << vision.err();
  botlab_msgs::camera_frame_t corrupt = frame(1000);
  corrupt.data.resize(corrupt.data.size() / 3);
  corrupt.num_bytes = static_cast<int32_t>(corrupt.data.size());
  bus.publish(channels::kCameraFrame, corrupt);
  const cv::Mat small(180, 320, CV_8UC3, cv::Scalar(90, 90, 90));
  bus.publish(channels::kCameraFrame, vision::encode_frame(small, cam.intrinsics().scaled(320, 180), 1001));
  bus.publish(channels::kCameraFrame, frame(1002));
  while (!answered.count(1002) && std::chrono::steady_clock::now() < deadline) bus.handle_timeout(100);
  EXPECT_TRUE(vision.running());
  vision.stop();
  vision.drain();
  ASSERT_TRUE(answered.count(1002)) << vision.err();
  EXPECT_EQ(answered[1002], 1);  // the yellow cone
  EXPECT_FALSE(answered.count(1000));
  EXPECT_FALSE(answered.count(1001));
  const std::string log = vision.out() + vision.err();
  EXPECT_NE(log.find("not a valid JPEG"), std::string::npos) << log;
  EXPECT_NE(log.find("320x180"), std::string::npos) << log;
}

TEST(VisionProcess, AMissingModelIsAClearErrorAndTagsStillWork) {
  const std::string url = "udpm://239.255.76.67:8133?ttl=0";
  LcmBus bus(url);
  std::optional<mbot_lcm_msgs::mbot_apriltag_array_t> tags;
  bus.subscribe<mbot_lcm_msgs::mbot_apriltag_array_t>(channels::kAprilTagArray, [&](const auto& m) { tags = m; });
  ChildProcess vision(BOTLAB_BIN_DIR "/mbot_vision",
                      {"--lcm-url", url, "--duration", "60", "--detector.model", "/nonexistent/detector.onnx"});
  const vision::PinholeCamera cam = vision::default_camera();
  sim::SceneObjects objects;
  objects.blocks.push_back(sim::Block{0.5, 0.0, M_PI, 4});
  const sim::World world = sim::World::from_segments({sim::Segment{{3, -2}, {3, 2}}});
  const sim::RenderedFrame f = sim::CameraRenderer(cam).render(world, objects, Pose2D{});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  for (int64_t utime = 1; !tags && std::chrono::steady_clock::now() < deadline; ++utime) {
    bus.publish(channels::kCameraFrame, sim::to_camera_frame(f, cam.intrinsics(), utime, 90));
    bus.handle_timeout(100);
  }
  vision.stop();
  vision.drain();
  ASSERT_TRUE(tags) << vision.err();
  ASSERT_EQ(tags->array_size, 1);
  EXPECT_EQ(tags->detections[0].tag_id, 4);
  // The tag's centre is 383 mm ahead of and 73 mm below the camera, which looks 10 deg down.
  EXPECT_NEAR(tags->detections[0].pose.z, 383.0 * std::cos(10.0 * M_PI / 180.0) + 73.0 * std::sin(10.0 * M_PI / 180.0), 10.0);
  const std::string log = vision.out() + vision.err();
  EXPECT_NE(log.find("/nonexistent/detector.onnx"), std::string::npos) << log;
}

}  // namespace
}  // namespace botlab
