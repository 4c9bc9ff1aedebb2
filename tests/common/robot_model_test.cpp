#include <gtest/gtest.h>

#include <regex>

#include "common/robot_model.hpp"

using namespace botlab;

TEST(RobotModel, ShippedUrdfHasTheMBotClassicGeometry) {
  const RobotModel m = load_robot_model(std::string(BOTLAB_REPO_DIR) + "/urdf/mbot_classic.urdf");
  EXPECT_EQ(m.name, "mbot_classic");
  EXPECT_NEAR(m.wheel_radius, 0.04185, 1e-9);
  EXPECT_NEAR(m.track_width, 0.15572, 1e-9);
  EXPECT_NEAR(m.half_track(), 0.07786, 1e-9);
  EXPECT_NEAR(2 * m.footprint_radius, 0.205, 1e-9);
  EXPECT_NEAR(m.lidar_mount.x, 0.0, 1e-9);
  EXPECT_NEAR(m.lidar_mount.theta, 0.0, 1e-9);
  EXPECT_GT(m.lidar_height, 0.0);
  // Mirror-mounted wheels: forward turns the left motor positive, the right negative.
  EXPECT_EQ(m.left_wheel_direction, 1);
  EXPECT_EQ(m.right_wheel_direction, -1);
  EXPECT_NO_THROW(default_robot_model());
}

TEST(RobotModel, MalformedXmlGivesAClearError) {
  try {
    parse_robot_model("<robot name='x'><link name='base_link'>", "broken.urdf");
    FAIL() << "no error";
  } catch (const RobotModelError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.urdf"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("not a valid URDF"), std::string::npos);
  }
}

TEST(RobotModel, MissingLinkIsNamed) {
  const std::string urdf = R"(<robot name="r"><link name="base_link"/></robot>)";
  try {
    parse_robot_model(urdf, "r.urdf");
    FAIL() << "no error";
  } catch (const RobotModelError& e) {
    EXPECT_NE(std::string(e.what()).find("left_wheel"), std::string::npos) << e.what();
  }
}

TEST(RobotModel, MissingFileIsAnError) {
  EXPECT_THROW(load_robot_model("/nonexistent.urdf"), RobotModelError);
}
