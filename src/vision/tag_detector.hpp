#pragma once
// AprilTag blocks: tagCustom48h12 detection with libapriltag and the pose from the tag's size.
// The pose is the tag frame (x right, y down, z into the tag) in the camera's optical frame.
#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vision/object_classes.hpp"
#include "vision/pinhole.hpp"

namespace botlab::vision {

struct TagParams {
  double tag_size = kTagBorderSize;  // m, the black border's edge
  double decimate = 1.0;             // quad_decimate
  int max_hamming = 1;               // reject detections that corrected more bits
  double min_margin = 20.0;          // decision margin

  template <class V>
  void visit(V& v) {
    v("tag_size", tag_size, "tag black-border edge (m): 54 mm x 6/10 for tagCustom48h12");
    v("decimate", decimate, "AprilTag quad_decimate");
    v("max_hamming", max_hamming, "maximum corrected bits");
    v("min_margin", min_margin, "minimum decision margin");
  }
};

struct TagDetection {
  int id = 0;
  std::array<cv::Point2d, 4> corners;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // optical frame, m
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double reprojection_error = 0.0;
};

class TagDetector {
 public:
  TagDetector(Intrinsics intrinsics, TagParams params = {});
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  /// Tags in an 8-bit grey or BGR image of the intrinsics' size (throws std::invalid_argument
  /// otherwise).
  std::vector<TagDetection> detect(const cv::Mat& image) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Intrinsics k_;
  TagParams params_;
};

/// Roll, pitch, yaw (Z-Y-X) and the quaternion (w, x, y, z) of a rotation, as pose3D_t carries them.
std::array<double, 3> rpy_of(const Eigen::Matrix3d& r);
std::array<double, 4> quaternion_of(const Eigen::Matrix3d& r);

}  // namespace botlab::vision
