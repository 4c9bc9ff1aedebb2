// The shipped detector on committed frames (tests/vision/data/frames: rendered from scene stream
// seed 4, not used in training), and the pipeline's behaviour on bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "sim/camera_renderer.hpp"
#include "vision/evaluation.hpp"
#include "vision/frame_codec.hpp"
#include "vision/object_classes.hpp"
#include "vision/vision_pipeline.hpp"

namespace botlab::vision {
namespace {

namespace fs = std::filesystem;
const fs::path kFrames = fs::path(BOTLAB_REPO_DIR) / "tests/vision/data/frames";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Detector, FindsTheLabelledObjectsOfCommittedFrames) {
  Detector detector(DetectorParams{});
  EvalSet set;
  int labels = 0, matched = 0;
  for (const auto& e : fs::directory_iterator(kFrames / "images")) {
    const cv::Mat img = cv::imread(e.path().string());
    ASSERT_FALSE(img.empty());
    const auto truth = parse_yolo_labels(read(kFrames / "labels" / (e.path().stem().string() + ".txt")), img.cols, img.rows);
    const auto dets = detector.detect(img);
    for (int m : match_labels(dets, truth, 0.5)) matched += m >= 0;
    labels += static_cast<int>(truth.size());
    set.detections.push_back(dets);
    set.labels.push_back(truth);
  }
  ASSERT_GE(labels, 10);
  EXPECT_GE(matched, labels - 1) << matched << " of " << labels << " labels found with IoU >= 0.5 and the right class";
  EXPECT_GE(mean_average_precision(set, kNumClasses).map50, 0.9);
}

TEST(Detector, RejectsBadInputClearly) {
  DetectorParams p;
  p.model = "/nonexistent/model.onnx";
  try {
    Detector d(p);
    ADD_FAILURE();
  } catch (const DetectorError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/model.onnx"), std::string::npos) << e.what();
  }
  const fs::path junk = fs::temp_directory_path() / "botlab_vision_junk.onnx";
  std::ofstream(junk) << "not a model";
  p.model = junk.string();
  EXPECT_THROW(Detector d(p), DetectorError);
  fs::remove(junk);
  Detector d(DetectorParams{});
  EXPECT_THROW(d.detect(cv::Mat()), DetectorError);
  EXPECT_THROW(d.detect(cv::Mat(360, 640, CV_8UC1)), DetectorError);
  // Another size is letterboxed, not rejected.
  EXPECT_NO_THROW(d.detect(cv::Mat(480, 640, CV_8UC3, cv::Scalar(100, 100, 100))));
}

TEST(VisionPipeline, WithoutAModelItSaysSoAndStillFindsTags) {
  const PinholeCamera cam = default_camera();
  VisionParams params;
  params.detector.model = "/nonexistent/model.onnx";
  VisionPipeline pipeline(cam, params);
  EXPECT_FALSE(pipeline.has_detector());
  EXPECT_NE(pipeline.detector_error().find("/nonexistent/model.onnx"), std::string::npos);
  sim::SceneObjects objects;
  objects.blocks.push_back(sim::Block{0.6, 0.0, M_PI, 9});
  objects.cones.push_back(sim::Cone{0.8, 0.2, 2});
  const sim::World world = sim::World::from_segments({sim::Segment{{3, -2}, {3, 2}}});
  const sim::RenderedFrame f = sim::CameraRenderer(cam).render(world, objects, Pose2D{});
  const VisionResult r = pipeline.process(f.bgr);
  EXPECT_TRUE(r.cones.empty());
  ASSERT_EQ(r.tags.size(), 1u);
  EXPECT_EQ(r.tags[0].id, 9);
  EXPECT_THROW(pipeline.process(cv::Mat(240, 320, CV_8UC3)), FrameError);
  EXPECT_THROW(pipeline.process(cv::Mat()), FrameError);
}

TEST(VisionPipeline, PlacesARenderedConeInTheRobotAndMapFrames) {
  const PinholeCamera cam = default_camera();
  VisionPipeline pipeline(cam, VisionParams{});
  ASSERT_TRUE(pipeline.has_detector()) << pipeline.detector_error();
  sim::SceneObjects objects;
  objects.cones.push_back(sim::Cone{0.9, -0.1, 3});
  const sim::World world = sim::World::from_segments({sim::Segment{{3, -2}, {3, 2}}});
  const sim::RenderedFrame f = sim::CameraRenderer(cam).render(world, objects, Pose2D{});
  const Pose2D map_pose{1.0, 2.0, M_PI / 2};
  const VisionResult r = pipeline.process(f.bgr, map_pose);
  ASSERT_EQ(r.cones.size(), 1u);
  EXPECT_EQ(r.cones[0].detection.class_id, 3);
  ASSERT_TRUE(r.cones[0].range.ground_base);
  EXPECT_LT((r.cones[0].range.ground_base->head<2>() - Eigen::Vector2d(0.9, -0.1)).norm(), 0.05 * 0.82);
  ASSERT_TRUE(r.cones[0].map);
  // Map = pose (+) robot frame: (1 + 0.1, 2 + 0.9) for a quarter turn.
  EXPECT_NEAR(r.cones[0].map->x, 1.0 - r.cones[0].range.ground_base->y(), 1e-6);
  EXPECT_NEAR(r.cones[0].map->y, 2.0 + r.cones[0].range.ground_base->x(), 1e-6);
}

}  // namespace
}  // namespace botlab::vision
