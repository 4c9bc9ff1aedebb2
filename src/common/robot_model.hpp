#pragma once
// The robot's geometry, read with urdfdom from urdf/mbot_classic.urdf. Processes take geometry
// from here, never from scattered constants.
#include <stdexcept>
#include <string>

#include "common/pose2d.hpp"

namespace botlab {

class RobotModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RobotModel {
  std::string name;
  double wheel_radius = 0.0;      // m
  double track_width = 0.0;       // m, between the wheel centres
  double footprint_radius = 0.0;  // m, radius of the base cylinder
  Pose2D lidar_mount;             // lidar frame in the base frame (x, y, yaw)
  double lidar_height = 0.0;      // m above the floor
  /// +1 if the joint axis is +y in the base frame (forward motion turns it positive), else -1.
  int left_wheel_direction = 1;
  int right_wheel_direction = -1;

  double half_track() const { return 0.5 * track_width; }
};

/// The URDF shipped with botlab (urdf/mbot_classic.urdf in the source tree, or $BOTLAB_URDF).
std::string default_urdf_path();

/// Loads and validates a robot description: needs links base_link, left_wheel, right_wheel,
/// lidar_link with the joints that attach them, cylinder collision shapes for the wheels and the
/// base. Throws RobotModelError with the file and the problem on anything else.
RobotModel load_robot_model(const std::string& urdf_path);
RobotModel parse_robot_model(const std::string& urdf_xml, const std::string& source_name = "<urdf>");

/// The default model, loaded once (throws like load_robot_model).
const RobotModel& default_robot_model();

}  // namespace botlab
