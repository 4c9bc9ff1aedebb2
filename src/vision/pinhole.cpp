#include "vision/pinhole.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <urdf_parser/urdf_parser.h>

#include "common/robot_model.hpp"

namespace botlab::vision {

Intrinsics Intrinsics::scaled(int new_width, int new_height) const {
  const double sx = static_cast<double>(new_width) / width;
  const double sy = static_cast<double>(new_height) / height;
  return Intrinsics{new_width, new_height, fx * sx, fy * sy, cx * sx, cy * sy};
}

PinholeCamera::PinholeCamera(Intrinsics intrinsics, CameraMount mount) : k_(intrinsics), mount_(mount) {
  if (!(k_.width > 0 && k_.height > 0 && k_.fx > 0.0 && k_.fy > 0.0))
    throw CameraModelError("camera: width, height, fx and fy must be positive");
  // URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Matrix3d base_from_link =
      (Eigen::AngleAxisd(mount.yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(mount.pitch, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(mount.roll, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  Eigen::Matrix3d link_from_optical;
  link_from_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  base_from_optical_ = Eigen::Isometry3d::Identity();
  base_from_optical_.linear() = base_from_link * link_from_optical;
  base_from_optical_.translation() = Eigen::Vector3d(mount.x, mount.y, mount.z);
}

std::optional<Eigen::Vector2d> PinholeCamera::project(const Eigen::Vector3d& p) const {
  if (!(p.z() > 1e-3)) return std::nullopt;
  return Eigen::Vector2d(k_.fx * p.x() / p.z() + k_.cx, k_.fy * p.y() / p.z() + k_.cy);
}

Eigen::Vector3d PinholeCamera::ray(double u, double v) const {
  return Eigen::Vector3d((u - k_.cx) / k_.fx, (v - k_.cy) / k_.fy, 1.0).normalized();
}

std::optional<Eigen::Vector3d> PinholeCamera::floor_point(double u, double v) const {
  const Eigen::Vector3d d = base_from_optical_.linear() * ray(u, v);
  const Eigen::Vector3d o = base_from_optical_.translation();
  if (!(d.z() < -1e-9)) return std::nullopt;
  const double t = -o.z() / d.z();
  return Eigen::Vector3d(o + t * d);
}

Intrinsics intrinsics_from_params(const CameraParams& p) {
  const Intrinsics native{p.native_width, p.native_height, p.fx, p.fy, p.cx, p.cy};
  if (p.width <= 0 || p.height <= 0 || p.native_width <= 0 || p.native_height <= 0)
    throw CameraModelError("camera: image sizes must be positive");
  return native.scaled(p.width, p.height);
}

CameraMount parse_camera_mount(const std::string& xml, const std::string& source_name) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw CameraModelError(source_name + ": not a valid URDF");
  const urdf::JointConstSharedPtr joint = model->getJoint("camera_joint");
  if (!joint) throw CameraModelError(source_name + ": no joint 'camera_joint'");
  if (joint->parent_link_name != "base_footprint")
    throw CameraModelError(source_name + ": camera_joint's parent must be base_footprint, is '" +
                           joint->parent_link_name + "'");
  const auto& t = joint->parent_to_joint_origin_transform;
  CameraMount m;
  m.x = t.position.x;
  m.y = t.position.y;
  m.z = t.position.z;
  t.rotation.getRPY(m.roll, m.pitch, m.yaw);
  return m;
}

CameraMount load_camera_mount(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CameraModelError(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_camera_mount(ss.str(), path);
}

PinholeCamera default_camera(const CameraParams& params) {
  return PinholeCamera(intrinsics_from_params(params), load_camera_mount(default_urdf_path()));
}

}  // namespace botlab::vision
