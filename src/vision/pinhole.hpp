#pragma once
// The pinhole camera: intrinsics, the mount on the robot, and the geometry both the simulator's
// renderer and the detector's range estimate use. Frames: base (x forward, y left, z up, origin
// on the floor under the rotation centre); optical (z forward, x right, y down).
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vision/camera_params.hpp"

namespace botlab::vision {

class CameraModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Intrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  /// The same lens at another image size (pixel centres scale about the image's corner).
  Intrinsics scaled(int new_width, int new_height) const;
};

/// The camera_link's pose in the base frame (URDF convention: rpy, positive pitch tilts down).
struct CameraMount {
  double x = 0.0, y = 0.0, z = 0.0;
  double roll = 0.0, pitch = 0.0, yaw = 0.0;
};

class PinholeCamera {
 public:
  PinholeCamera(Intrinsics intrinsics, CameraMount mount);

  const Intrinsics& intrinsics() const { return k_; }
  const CameraMount& mount() const { return mount_; }
  /// optical -> base.
  const Eigen::Isometry3d& base_from_optical() const { return base_from_optical_; }

  /// Pixel of an optical-frame point; nullopt behind the camera (z <= 1 mm).
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_optical) const;
  /// Unit ray through a pixel, optical frame.
  Eigen::Vector3d ray(double u, double v) const;
  /// Where the ray through (u, v) meets the floor (base z = 0), base frame; nullopt at or above
  /// the horizon.
  std::optional<Eigen::Vector3d> floor_point(double u, double v) const;

 private:
  Intrinsics k_;
  CameraMount mount_;
  Eigen::Isometry3d base_from_optical_;
};

/// Intrinsics from the camera parameters, scaled to params.width x params.height.
Intrinsics intrinsics_from_params(const CameraParams& params);

/// The mount from the URDF's camera_joint (parent base_footprint). Throws CameraModelError.
CameraMount load_camera_mount(const std::string& urdf_path);
CameraMount parse_camera_mount(const std::string& urdf_xml, const std::string& source_name = "<urdf>");

/// The camera of the shipped URDF (common/robot_model.hpp's default_urdf_path) with `params`.
PinholeCamera default_camera(const CameraParams& params = {});

}  // namespace botlab::vision
