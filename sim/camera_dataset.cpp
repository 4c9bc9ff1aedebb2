#include "sim/camera_dataset.hpp"

#include <cmath>
#include <sstream>

#include "common/random.hpp"
#include "vision/object_classes.hpp"

namespace botlab::sim {

CameraScene random_camera_scene(const vision::PinholeCamera& camera, uint64_t seed, uint64_t index,
                                const CameraSceneOptions& options) {
  cv::RNG rng(seed * 0x9E3779B97F4A7C15ULL + index * 0xD1B54A32D192ED03ULL + 1);
  CameraScene scene;
  // An arena, the robot inside it facing anywhere.
  const double w = rng.uniform(1.6, 4.0), h = rng.uniform(1.6, 4.0);
  std::vector<Segment> walls = {Segment{{0, 0}, {w, 0}}, Segment{{w, 0}, {w, h}}, Segment{{w, h}, {0, h}}, Segment{{0, h}, {0, 0}}};
  if (rng.uniform(0.0, 1.0) < 0.5) {  // an inner wall
    const double x = rng.uniform(0.3, w - 0.3), y = rng.uniform(0.3, h - 0.3), a = rng.uniform(0.0, M_PI), l = rng.uniform(0.3, 1.2);
    walls.push_back(Segment{{x, y}, {x + l * std::cos(a), y + l * std::sin(a)}});
  }
  scene.world = World::from_segments(walls);
  // The robot faces roughly towards the arena's centre, so most views look across the floor.
  const double rx = rng.uniform(0.2, w - 0.2), ry = rng.uniform(0.2, h - 0.2);
  scene.robot = Pose2D{rx, ry, std::atan2(0.5 * h - ry, 0.5 * w - rx) + rng.uniform(-1.2, 1.2)};
  // Objects: mostly inside the horizontal field of view, some just outside (cut by the edge).
  const auto& k = camera.intrinsics();
  const double half_fov = std::atan2(0.5 * k.width, k.fx) * 1.15;
  auto place = [&](double& x, double& y) {
    const double r = options.min_range + (options.max_range - options.min_range) * std::pow(rng.uniform(0.0, 1.0), 1.3);
    const double b = rng.uniform(-half_fov, half_fov);
    const Eigen::Vector3d cam = camera.base_from_optical().translation();
    const double bx = cam.x() + r * std::cos(b), by = cam.y() + r * std::sin(b);
    x = scene.robot.x + bx * std::cos(scene.robot.theta) - by * std::sin(scene.robot.theta);
    y = scene.robot.y + bx * std::sin(scene.robot.theta) + by * std::cos(scene.robot.theta);
  };
  auto free = [&](double x, double y, double radius) {
    if (x < radius || y < radius || x > w - radius || y > h - radius || scene.world.clearance(x, y, 1.0) < radius) return false;
    for (const Cone& c : scene.objects.cones)
      if (std::hypot(c.x - x, c.y - y) < radius + vision::kConeBaseRadius) return false;
    for (const Block& b : scene.objects.blocks)
      if (std::hypot(b.x - x, b.y - y) < radius + vision::kBlockSize) return false;
    return true;
  };
  const int n_cones = rng.uniform(1, options.max_cones + 1), n_blocks = rng.uniform(0, options.max_blocks + 1);
  for (int i = 0; i < n_cones; ++i) {
    double x = 0, y = 0;
    place(x, y);
    if (free(x, y, vision::kConeBaseRadius + 0.01)) scene.objects.cones.push_back(Cone{x, y, rng.uniform(0, 5)});
  }
  for (int i = 0; i < n_blocks; ++i) {
    double x = 0, y = 0;
    place(x, y);
    if (free(x, y, vision::kBlockSize)) scene.objects.blocks.push_back(Block{x, y, rng.uniform(-M_PI, M_PI), rng.uniform(0, 30)});
  }
  RenderConditions& c = scene.conditions;
  c.brightness = rng.uniform(0.6, 1.35);
  c.ambient = rng.uniform(0.3, 0.7);
  c.light_azimuth = rng.uniform(-M_PI, M_PI);
  c.light_elevation = rng.uniform(0.4, 1.4);
  c.gradient = rng.uniform(-0.25, 0.25);
  c.gradient_angle = rng.uniform(-M_PI, M_PI);
  c.noise_sigma = rng.uniform(0.5, 6.0);
  c.linear_speed = rng.uniform(0.0, 1.0) < 0.3 ? rng.uniform(0.0, 0.5) : 0.0;
  c.angular_speed = rng.uniform(0.0, 1.0) < 0.3 ? rng.uniform(-1.5, 1.5) : 0.0;
  c.colour_jitter = 0.12;
  c.seed = seed * 1000003ULL + index;
  return scene;
}

std::string yolo_labels(const RenderedFrame& frame, int width, int height) {
  std::ostringstream out;
  out.precision(6);
  out << std::fixed;
  for (const TruthObject& t : frame.objects) {
    out << t.class_id << " " << (t.box.x + 0.5 * t.box.width) / width << " " << (t.box.y + 0.5 * t.box.height) / height << " "
        << t.box.width / width << " " << t.box.height / height << "\n";
  }
  return out.str();
}

std::string truth_lines(const RenderedFrame& frame) {
  std::ostringstream out;
  out.precision(6);
  out << std::fixed;
  for (const TruthObject& t : frame.objects) {
    out << t.class_id << " " << t.tag_id << " " << t.position_optical.x() << " " << t.position_optical.y() << " "
        << t.position_optical.z() << " " << t.position_base.x() << " " << t.position_base.y() << " " << (t.tag_facing ? 1 : 0);
    for (int i = 0; i < 3; ++i) out << " " << t.tag_position_optical[i];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out << " " << t.tag_rotation_optical(r, c);
    out << "\n";
  }
  return out.str();
}

}  // namespace botlab::sim
