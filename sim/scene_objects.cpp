#include "sim/scene_objects.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "sim/world.hpp"
#include "vision/object_classes.hpp"

namespace botlab::sim {

SceneObjects parse_scene_objects(const std::string& text, const std::string& source_name) {
  SceneObjects out;
  std::istringstream lines(text);
  std::string line;
  int lineno = 0;
  while (std::getline(lines, line)) {
    ++lineno;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream in(line);
    std::string keyword;
    if (!(in >> keyword) || (keyword != "cone" && keyword != "block")) continue;
    const std::string where = source_name + ":" + std::to_string(lineno) + ": ";
    std::vector<std::string> toks;
    for (std::string t; in >> t;) toks.push_back(t);
    if (keyword == "cone") {
      if (toks.size() != 3) throw WorldError(where + "cone needs x y colour");
      const auto cls = vision::class_from_name(toks[2]);
      if (!cls || !vision::is_cone(*cls))
        throw WorldError(where + "unknown cone colour '" + toks[2] + "' (blue, green, pink, red, yellow)");
      out.cones.push_back(Cone{parse_world_number(toks[0], where), parse_world_number(toks[1], where), *cls});
    } else {
      if (toks.size() != 4) throw WorldError(where + "block needs x y yaw_deg tag_id");
      const double id = parse_world_number(toks[3], where);
      if (id < 0 || id != std::floor(id) || id > 42210) throw WorldError(where + "block tag_id must be an integer 0..42210");
      out.blocks.push_back(
          Block{parse_world_number(toks[0], where), parse_world_number(toks[1], where),
                parse_world_number(toks[2], where) * M_PI / 180.0, static_cast<int>(id)});
    }
  }
  return out;
}

SceneObjects load_scene_objects(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw WorldError(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene_objects(ss.str(), path);
}

std::string scene_objects_to_text(const SceneObjects& objects) {
  std::ostringstream out;
  out.precision(10);
  for (const Cone& c : objects.cones) {
    std::string colour = vision::kClassNames[c.class_id];
    colour.resize(colour.find('_'));
    out << "cone " << c.x << " " << c.y << " " << colour << "\n";
  }
  for (const Block& b : objects.blocks) out << "block " << b.x << " " << b.y << " " << b.yaw * 180.0 / M_PI << " " << b.tag_id << "\n";
  return out.str();
}

}  // namespace botlab::sim
