#pragma once
// The simulator's camera: renders what the MBot's pinhole camera sees of a world (floor, walls,
// cones, AprilTag blocks) with shading, a lighting gradient, sensor noise and motion blur, plus
// the ground truth of every visible object. A plain class: no I/O, no clock, deterministic for a
// given RenderConditions::seed.
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "common/pose2d.hpp"
#include "sim/scene_objects.hpp"
#include "sim/world.hpp"
#include "vision/pinhole.hpp"

namespace botlab::sim {

struct RenderConditions {
  double brightness = 1.0;       // global gain
  double ambient = 0.5;          // share of light that does not depend on the surface's normal
  double light_azimuth = 0.7;    // rad, world frame, direction the light comes from
  double light_elevation = 0.9;  // rad above the floor
  double gradient = 0.0;         // lighting gradient across the image, +-share of the brightness
  double gradient_angle = 0.0;   // rad, its direction in the image
  double noise_sigma = 2.0;      // grey levels, Gaussian sensor noise
  double linear_speed = 0.0;     // m/s, robot, for motion blur
  double angular_speed = 0.0;    // rad/s
  double exposure = 0.02;        // s
  double colour_jitter = 0.0;    // +-share each object's colour varies by
  uint64_t seed = 1;
};

struct TruthObject {
  int class_id = 0;                  // vision/object_classes.hpp
  int tag_id = -1;                   // blocks
  cv::Rect2d box;                    // visible pixels' bounding box
  int visible_pixels = 0;
  Eigen::Vector3d position_optical;  // cone: base centre on the floor; block: cube centre (m)
  Eigen::Vector3d position_base;     // the same in the robot's base frame
  // Blocks: the side face that looks most towards the camera, as the AprilTag pose convention has
  // it (x right, y down, z into the face), in the optical frame.
  bool tag_facing = false;
  Eigen::Vector3d tag_position_optical = Eigen::Vector3d::Zero();
  Eigen::Matrix3d tag_rotation_optical = Eigen::Matrix3d::Identity();
};

struct RenderedFrame {
  cv::Mat bgr;  // CV_8UC3, intrinsics' size
  std::vector<TruthObject> objects;
};

struct RendererOptions {
  double wall_height = 0.30;       // m
  int min_visible_pixels = 20;     // objects with fewer visible pixels are not in the truth
  double wall_chunk = 0.15;        // m, walls are drawn in pieces this long (painter's order)
};

class CameraRenderer {
 public:
  explicit CameraRenderer(vision::PinholeCamera camera, RendererOptions options = {});
  const vision::PinholeCamera& camera() const { return camera_; }

  /// The frame from the robot at `robot` (world frame). Grid worlds show no walls (only vector
  /// worlds' segments are drawn).
  RenderedFrame render(const World& world, const SceneObjects& objects, const Pose2D& robot,
                       const RenderConditions& conditions = {}) const;

 private:
  vision::PinholeCamera camera_;
  RendererOptions options_;
};

}  // namespace botlab::sim
