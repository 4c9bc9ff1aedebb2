// config/botlab.yaml is the one place a reader finds every parameter: it must hold every field of
// every module's parameter set, with exactly the compiled-in default, and nothing else.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

#include "common/params.hpp"
#include "firmware/host/config.hpp"
#include "motion/motion_node.hpp"
#include "planning/astar.hpp"
#include "planning/exploration.hpp"
#include "sim/lidar.hpp"
#include "sim/sim_params.hpp"
#include "slam/slam_params.hpp"
#include "vision/vision_pipeline.hpp"

using namespace botlab;
using botlab::params::Field;

namespace {

const std::string kConfig = std::string(BOTLAB_REPO_DIR) + "/config/botlab.yaml";

void collect_keys(const YAML::Node& node, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& kv : node) {
    const std::string key = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      collect_keys(kv.second, key + ".", out);
    } else {
      out.insert(key);
    }
  }
}

template <class P>
void expect_section_equals_defaults(const std::string& module) {
  SCOPED_TRACE(module);
  P from_file;
  const auto fields = params::fields_of(from_file);
  ASSERT_NO_THROW(params::apply_yaml_file(kConfig, module, fields));  // no unknown keys, right types
  P defaults;
  const auto default_fields = params::fields_of(defaults);
  ASSERT_EQ(fields.size(), default_fields.size());
  for (size_t i = 0; i < fields.size(); ++i) {
    EXPECT_EQ(params::to_string(fields[i]), params::to_string(default_fields[i]))
        << module << "." << fields[i].key << " in config/botlab.yaml differs from the code default";
  }
  const YAML::Node section = YAML::LoadFile(kConfig)[module];
  ASSERT_TRUE(section && section.IsMap()) << "config/botlab.yaml has no section " << module;
  std::set<std::string> in_file;
  collect_keys(section, "", in_file);
  for (const Field& f : default_fields) {
    EXPECT_TRUE(in_file.count(f.key)) << module << "." << f.key << " is missing from config/botlab.yaml";
  }
}

}  // namespace

TEST(ConfigFile, EverySectionIsAKnownModule) {
  const YAML::Node root = YAML::LoadFile(kConfig);
  ASSERT_TRUE(root.IsMap());
  const auto& known = params::known_modules();
  for (const auto& kv : root) {
    const std::string name = kv.first.as<std::string>();
    EXPECT_NE(std::find(known.begin(), known.end(), name), known.end()) << name;
  }
}

TEST(ConfigFile, FirmwareSectionEqualsTheDefaults) { expect_section_equals_defaults<firmware::FirmwareConfig>("firmware"); }
TEST(ConfigFile, SimSectionEqualsTheDefaults) { expect_section_equals_defaults<sim::SimParams>("sim"); }
TEST(ConfigFile, LidarSectionEqualsTheDefaults) { expect_section_equals_defaults<sim::LidarParams>("lidar"); }
TEST(ConfigFile, MotionSectionEqualsTheDefaults) { expect_section_equals_defaults<motion::MotionNodeParams>("motion"); }
TEST(ConfigFile, PlanningSectionEqualsTheDefaults) { expect_section_equals_defaults<planning::SearchParams>("planning"); }
TEST(ConfigFile, ExplorationSectionEqualsTheDefaults) {
  expect_section_equals_defaults<planning::ExplorationParams>("exploration");
}
TEST(ConfigFile, SlamSectionEqualsTheDefaults) { expect_section_equals_defaults<slam::SlamParams>("slam"); }
TEST(ConfigFile, VisionSectionEqualsTheDefaults) { expect_section_equals_defaults<vision::VisionParams>("vision"); }
