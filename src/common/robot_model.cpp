#include "common/robot_model.hpp"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#ifndef BOTLAB_REPO_DIR
#error "BOTLAB_REPO_DIR must be defined by the build"
#endif

namespace botlab {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw RobotModelError(source + ": " + what);
}

urdf::LinkConstSharedPtr require_link(const urdf::ModelInterface& model, const std::string& name,
                                      const std::string& source) {
  auto link = model.getLink(name);
  if (!link) fail(source, "missing link '" + name + "'");
  return link;
}

urdf::JointConstSharedPtr parent_joint(const urdf::LinkConstSharedPtr& link, const std::string& source) {
  if (!link->parent_joint) fail(source, "link '" + link->name + "' is not attached by a joint");
  return link->parent_joint;
}

double cylinder_radius(const urdf::LinkConstSharedPtr& link, const std::string& source) {
  if (!link->collision || !link->collision->geometry ||
      link->collision->geometry->type != urdf::Geometry::CYLINDER) {
    fail(source, "link '" + link->name + "' needs a cylinder collision geometry");
  }
  const auto* cyl = dynamic_cast<const urdf::Cylinder*>(link->collision->geometry.get());
  if (cyl == nullptr || !(cyl->radius > 0.0) || !std::isfinite(cyl->radius)) {
    fail(source, "link '" + link->name + "' has a non-positive cylinder radius");
  }
  return cyl->radius;
}

// The joint's origin in the base_footprint frame (walks up the tree; base_link may sit on top).
urdf::Pose pose_in_root(const urdf::LinkConstSharedPtr& link, const std::string& source) {
  urdf::Pose total;  // identity
  for (auto l = link; l && l->parent_joint; l = l->getParent()) {
    const auto& p = l->parent_joint->parent_to_joint_origin_transform;
    urdf::Pose composed;
    const urdf::Vector3 rotated = p.rotation * total.position;
    composed.position = urdf::Vector3(p.position.x + rotated.x, p.position.y + rotated.y, p.position.z + rotated.z);
    composed.rotation = p.rotation * total.rotation;
    total = composed;
  }
  if (!std::isfinite(total.position.x) || !std::isfinite(total.position.y) || !std::isfinite(total.position.z)) {
    fail(source, "link '" + link->name + "' has a non-finite origin");
  }
  return total;
}

double yaw_of(const urdf::Rotation& r) {
  double roll = 0, pitch = 0, yaw = 0;
  r.getRPY(roll, pitch, yaw);
  return yaw;
}

int axis_direction_y(const urdf::Pose& pose, const urdf::JointConstSharedPtr& joint, const std::string& source) {
  const urdf::Vector3 axis = pose.rotation * joint->axis;
  if (std::abs(std::abs(axis.y) - 1.0) > 1e-3) {
    fail(source, "joint '" + joint->name + "' must turn about the robot's y axis");
  }
  return axis.y > 0 ? 1 : -1;
}

}  // namespace

std::string default_urdf_path() {
  if (const char* env = std::getenv("BOTLAB_URDF"); env != nullptr && *env != '\0') {
    return env;
  }
  return std::string(BOTLAB_REPO_DIR) + "/urdf/mbot_classic.urdf";
}

RobotModel parse_robot_model(const std::string& urdf_xml, const std::string& source) {
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(urdf_xml);
  } catch (const std::exception& e) {
    fail(source, std::string("not a valid URDF: ") + e.what());
  }
  if (!model) fail(source, "not a valid URDF (urdfdom could not parse it)");

  RobotModel out;
  out.name = model->getName();
  const auto base = require_link(*model, "base_link", source);
  const auto left = require_link(*model, "left_wheel", source);
  const auto right = require_link(*model, "right_wheel", source);
  const auto lidar = require_link(*model, "lidar_link", source);

  out.footprint_radius = cylinder_radius(base, source);
  const double left_radius = cylinder_radius(left, source);
  const double right_radius = cylinder_radius(right, source);
  if (std::abs(left_radius - right_radius) > 1e-9) {
    fail(source, "left and right wheel radii differ");
  }
  out.wheel_radius = left_radius;

  const auto left_pose = pose_in_root(left, source);
  const auto right_pose = pose_in_root(right, source);
  if (!(left_pose.position.y > 0.0) || !(right_pose.position.y < 0.0)) {
    fail(source, "left_wheel must be at +y and right_wheel at -y");
  }
  out.track_width = left_pose.position.y - right_pose.position.y;
  out.left_wheel_direction = axis_direction_y(left_pose, parent_joint(left, source), source);
  out.right_wheel_direction = axis_direction_y(right_pose, parent_joint(right, source), source);

  const auto lidar_pose = pose_in_root(lidar, source);
  out.lidar_mount = {lidar_pose.position.x, lidar_pose.position.y, yaw_of(lidar_pose.rotation)};
  out.lidar_height = lidar_pose.position.z;
  return out;
}

RobotModel load_robot_model(const std::string& urdf_path) {
  std::ifstream in(urdf_path);
  if (!in) {
    throw RobotModelError(urdf_path + ": cannot open robot description");
  }
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_robot_model(buf.str(), urdf_path);
}

const RobotModel& default_robot_model() {
  static const RobotModel model = load_robot_model(default_urdf_path());
  return model;
}

}  // namespace botlab
