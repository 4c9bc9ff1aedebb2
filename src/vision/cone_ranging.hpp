#pragma once
// Where a detected cone is, from its box, two ways:
//  - ground plane: the ray through the box's bottom centre meets the floor (camera height and tilt
//    from the URDF) at the base's nearest point; the centre is one base radius further along;
//  - box height (upstream's rule): forward distance z = fy * 80 mm / box height in pixels.
// Pure geometry, no I/O.
#include <optional>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "vision/pinhole.hpp"

namespace botlab::vision {

struct ConeRange {
  std::optional<Eigen::Vector3d> ground_base;     // base frame (m), the cone's axis on the floor
  std::optional<Eigen::Vector3d> ground_optical;  // the same, optical frame
  Eigen::Vector3d box_height_optical;             // optical frame (m), from the box height
};

class ConeRanger {
 public:
  explicit ConeRanger(PinholeCamera camera) : camera_(std::move(camera)) {}
  ConeRange range(const cv::Rect2f& box) const;
  const PinholeCamera& camera() const { return camera_; }

 private:
  PinholeCamera camera_;
};

}  // namespace botlab::vision
