#pragma once
// The objects a world places for the camera, from the same .world file as the walls:
//   cone x y colour            a toy cone (blue, green, pink, red, yellow), metres
//   block x y yaw_deg tag_id   a 54 mm cube with a tagCustom48h12 tag on each side
// World parsing (sim/world.hpp) skips these lines; parse_scene_objects reads only them.
#include <cstdint>
#include <string>
#include <vector>

namespace botlab::sim {

struct Cone {
  double x = 0.0, y = 0.0;
  int class_id = 0;  // vision/object_classes.hpp: 0..4
};

struct Block {
  double x = 0.0, y = 0.0, yaw = 0.0;  // m, rad
  int tag_id = 0;
};

struct SceneObjects {
  std::vector<Cone> cones;
  std::vector<Block> blocks;
  std::size_t size() const { return cones.size() + blocks.size(); }
};

/// Throws WorldError "source:line: problem" on a malformed cone or block line.
SceneObjects parse_scene_objects(const std::string& text, const std::string& source_name = "<world>");
SceneObjects load_scene_objects(const std::string& path);
/// The .world lines of the objects.
std::string scene_objects_to_text(const SceneObjects& objects);

}  // namespace botlab::sim
