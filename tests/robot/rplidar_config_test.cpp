// config/botlab.yaml's rplidar section holds every rplidar_driver parameter with its code default.
#include <gtest/gtest.h>

#include "common/params.hpp"
#include "rplidar/params.hpp"

using namespace botlab;

TEST(RplidarConfig, SectionEqualsTheDefaults) {
  rplidar::RplidarParams from_file, defaults;
  const auto fields = params::fields_of(from_file);
  ASSERT_NO_THROW(params::apply_yaml_file(std::string(BOTLAB_REPO_DIR) + "/config/botlab.yaml", "rplidar", fields));
  const auto want = params::fields_of(defaults);
  ASSERT_EQ(fields.size(), want.size());
  for (std::size_t i = 0; i < fields.size(); ++i) EXPECT_EQ(params::to_string(fields[i]), params::to_string(want[i])) << fields[i].key;
  const std::string dump = params::dump_yaml("rplidar", want);
  for (const auto& f : want) EXPECT_NE(dump.find(f.key.substr(f.key.rfind('.') + 1)), std::string::npos) << f.key;
}
