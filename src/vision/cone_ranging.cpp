#include "vision/cone_ranging.hpp"

#include "vision/object_classes.hpp"

namespace botlab::vision {

ConeRange ConeRanger::range(const cv::Rect2f& box) const {
  const Intrinsics& k = camera_.intrinsics();
  ConeRange r;
  const double u = box.x + 0.5 * box.width;
  const double v_bottom = box.y + box.height;
  if (auto p = camera_.floor_point(u, v_bottom)) {
    const Eigen::Vector3d cam = camera_.base_from_optical().translation();
    Eigen::Vector3d dir(p->x() - cam.x(), p->y() - cam.y(), 0.0);
    if (dir.norm() > 1e-9) dir.normalize();
    const Eigen::Vector3d centre = *p + dir * kConeBaseRadius;
    r.ground_base = centre;
    r.ground_optical = camera_.base_from_optical().inverse() * centre;
  }
  const double z = box.height > 0.0f ? k.fy * kConeHeight / box.height : 0.0;
  const double v_mid = box.y + 0.5 * box.height;
  r.box_height_optical = Eigen::Vector3d((u - k.cx) * z / k.fx, (v_mid - k.cy) * z / k.fy, z);
  return r;
}

}  // namespace botlab::vision
