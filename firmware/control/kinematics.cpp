#include "firmware/control/kinematics.hpp"

namespace botlab::firmware {

WheelSpeeds body_to_wheels(const BodyTwist& twist, const Geometry& g) {
  const double w_right_forward = (twist.vx + g.half_track() * twist.wz) / g.wheel_radius;  // eq. 7
  const double w_left_forward = (twist.vx - g.half_track() * twist.wz) / g.wheel_radius;   // eq. 8
  return WheelSpeeds{w_left_forward, -w_right_forward};
}

BodyTwist wheels_to_body(const WheelSpeeds& wheels, const Geometry& g) {
  const double w_left_forward = wheels.left;
  const double w_right_forward = -wheels.right;
  BodyTwist t;
  t.vx = g.wheel_radius * (w_left_forward + w_right_forward) / 2.0;         // eq. 2
  t.wz = g.wheel_radius * (w_right_forward - w_left_forward) / g.track_width;  // eq. 3
  return t;
}

}  // namespace botlab::firmware
