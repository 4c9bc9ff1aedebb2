#pragma once
// The firmware's plain-number geometry from the robot model (URDF).
#include "common/robot_model.hpp"
#include "firmware/control/geometry.hpp"
#include "firmware/plant/plant.hpp"

namespace botlab::firmware {

inline Geometry geometry_from(const RobotModel& model) {
  Geometry g;
  g.wheel_radius = model.wheel_radius;
  g.track_width = model.track_width;
  return g;
}

/// Copies the model's geometry into plant parameters.
inline void apply_geometry(const RobotModel& model, plant::PlantParams& params) {
  params.wheel_radius = model.wheel_radius;
  params.track_width = model.track_width;
}

}  // namespace botlab::firmware
