#include "vision/tag_detector.hpp"

#include <cstdlib>
#include <stdexcept>

#include <Eigen/Geometry>
#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/tagCustom48h12.h>
#include <opencv2/imgproc.hpp>

namespace botlab::vision {

struct TagDetector::Impl {
  apriltag_family_t* family = nullptr;
  apriltag_detector_t* detector = nullptr;
};

TagDetector::TagDetector(Intrinsics intrinsics, TagParams params)
    : impl_(std::make_unique<Impl>()), k_(intrinsics), params_(params) {
  impl_->family = tagCustom48h12_create();
  impl_->detector = apriltag_detector_create();
  apriltag_detector_add_family_bits(impl_->detector, impl_->family, std::max(0, params.max_hamming));
  impl_->detector->quad_decimate = static_cast<float>(params.decimate);
  impl_->detector->nthreads = 1;
  impl_->detector->refine_edges = 1;
}

TagDetector::~TagDetector() {
  apriltag_detector_destroy(impl_->detector);
  tagCustom48h12_destroy(impl_->family);
}

std::vector<TagDetection> TagDetector::detect(const cv::Mat& image) const {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    throw std::invalid_argument("tag detector: expected an 8-bit grey or BGR image");
  if (image.cols != k_.width || image.rows != k_.height)
    throw std::invalid_argument("tag detector: image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                                ", the camera " + std::to_string(k_.width) + "x" + std::to_string(k_.height));
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = image.isContinuous() ? image : image.clone();
  image_u8_t im{grey.cols, grey.rows, static_cast<int32_t>(grey.step[0]), grey.data};
  zarray_t* found = apriltag_detector_detect(impl_->detector, &im);
  std::vector<TagDetection> out;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found, i, &det);
    if (det->hamming > params_.max_hamming || det->decision_margin < params_.min_margin) continue;
    apriltag_detection_info_t info{det, params_.tag_size, k_.fx, k_.fy, k_.cx, k_.cy};
    apriltag_pose_t pose{nullptr, nullptr};
    TagDetection t;
    t.id = det->id;
    for (int c = 0; c < 4; ++c) t.corners[c] = cv::Point2d(det->p[c][0], det->p[c][1]);
    t.reprojection_error = estimate_tag_pose(&info, &pose);
    for (int r = 0; r < 3; ++r) {
      t.position[r] = pose.t->data[r];
      for (int c = 0; c < 3; ++c) t.rotation(r, c) = pose.R->data[r * 3 + c];
    }
    // libapriltag does not export matd_destroy; a matd_t is one allocation.
    std::free(pose.R);
    std::free(pose.t);
    out.push_back(t);
  }
  apriltag_detections_destroy(found);
  return out;
}

std::array<double, 3> rpy_of(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

std::array<double, 4> quaternion_of(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return {q.w(), q.x(), q.y(), q.z()};
}

}  // namespace botlab::vision
