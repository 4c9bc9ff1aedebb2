#pragma once
// mbot_vision's work on one frame, without I/O: detect cones and blocks (vision/detector.hpp),
// range the cones (vision/cone_ranging.hpp), find AprilTags (vision/tag_detector.hpp), and place
// cones in the robot and map frames.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/occupancy_grid.hpp"  // Point2
#include "common/pose2d.hpp"
#include "vision/camera_params.hpp"
#include "vision/cone_ranging.hpp"
#include "vision/detector.hpp"
#include "vision/tag_detector.hpp"

namespace botlab::vision {

struct VisionParams {
  CameraParams camera;
  DetectorParams detector;
  TagParams tags;
  bool detect_tags = true;

  template <class V>
  void visit(V& v) {
    v.section("camera", camera);
    v.section("detector", detector);
    v.section("tags", tags);
    v("detect_tags", detect_tags, "run the AprilTag detector");
  }
};

struct ConeResult {
  Detection detection;
  ConeRange range;
  std::optional<Point2> map;  // when a map pose was given
};

struct VisionResult {
  std::vector<ConeResult> cones;
  std::vector<Detection> blocks;
  std::vector<TagDetection> tags;
};

class VisionPipeline {
 public:
  /// A missing or broken model does not throw: the pipeline runs without the detector (tags
  /// only) and detector_error() says why.
  VisionPipeline(PinholeCamera camera, const VisionParams& params);
  ~VisionPipeline();

  /// Throws FrameError (vision/frame_codec.hpp) if the image is empty, not 8-bit BGR, or not
  /// the camera's size.
  VisionResult process(const cv::Mat& bgr, const std::optional<Pose2D>& map_pose = std::nullopt);

  bool has_detector() const { return detector_ != nullptr; }
  const std::string& detector_error() const { return detector_error_; }
  const PinholeCamera& camera() const { return ranger_.camera(); }

 private:
  ConeRanger ranger_;
  std::unique_ptr<Detector> detector_;
  std::string detector_error_;
  std::unique_ptr<TagDetector> tags_;
};

}  // namespace botlab::vision
