#pragma once
// Random camera scenes for detector data: a walled arena with cones and blocks mostly in the
// camera's view, a robot pose, and random lighting, noise and motion; plus the YOLO label and
// ground-truth text of a rendered frame. Deterministic in the seed; no I/O.
#include <cstdint>
#include <string>

#include "sim/camera_renderer.hpp"

namespace botlab::sim {

struct CameraScene {
  World world = World::from_segments({Segment{{-1, -1}, {1, -1}}});
  SceneObjects objects;
  Pose2D robot;
  RenderConditions conditions;
};

struct CameraSceneOptions {
  double min_range = 0.22;  // m, objects' distance from the camera
  double max_range = 2.6;
  int max_cones = 6;
  int max_blocks = 3;
};

/// Scene number `index` of the stream `seed` (any index, in any order).
CameraScene random_camera_scene(const vision::PinholeCamera& camera, uint64_t seed, uint64_t index,
                                const CameraSceneOptions& options = {});

/// YOLO label lines: "class cx cy w h", normalised by the image size.
std::string yolo_labels(const RenderedFrame& frame, int width, int height);

/// One line per object, in label order:
///   class tag_id ox oy oz bx by facing tx ty tz r00 r01 r02 r10 r11 r12 r20 r21 r22
/// (o: optical-frame position, m; b: base-frame x y; t, r: the facing tag's pose, optical frame).
std::string truth_lines(const RenderedFrame& frame);

}  // namespace botlab::sim
