#include "vision/vision_pipeline.hpp"

#include <cmath>

#include "vision/frame_codec.hpp"
#include "vision/object_classes.hpp"

namespace botlab::vision {

VisionPipeline::VisionPipeline(PinholeCamera camera, const VisionParams& params) : ranger_(camera) {
  try {
    detector_ = std::make_unique<Detector>(params.detector);
  } catch (const DetectorError& e) {
    detector_error_ = e.what();
  }
  if (params.detect_tags) tags_ = std::make_unique<TagDetector>(camera.intrinsics(), params.tags);
}

VisionPipeline::~VisionPipeline() = default;

VisionResult VisionPipeline::process(const cv::Mat& bgr, const std::optional<Pose2D>& map_pose) {
  const Intrinsics& k = ranger_.camera().intrinsics();
  if (bgr.empty() || bgr.type() != CV_8UC3) throw FrameError("frame is empty or not 8-bit BGR");
  if (bgr.cols != k.width || bgr.rows != k.height)
    throw FrameError("frame is " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) + ", the camera " +
                     std::to_string(k.width) + "x" + std::to_string(k.height) + " (vision.camera.width/height)");
  VisionResult r;
  if (detector_) {
    for (const Detection& d : detector_->detect(bgr)) {
      if (!is_cone(d.class_id)) {
        r.blocks.push_back(d);
        continue;
      }
      ConeResult c{d, ranger_.range(d.box), std::nullopt};
      if (map_pose && c.range.ground_base) {
        const double cs = std::cos(map_pose->theta), sn = std::sin(map_pose->theta);
        const Eigen::Vector3d& b = *c.range.ground_base;
        c.map = Point2{map_pose->x + cs * b.x() - sn * b.y(), map_pose->y + sn * b.x() + cs * b.y()};
      }
      r.cones.push_back(c);
    }
  }
  if (tags_) r.tags = tags_->detect(bgr);
  return r;
}

}  // namespace botlab::vision
