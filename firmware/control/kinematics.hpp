#pragma once
// Kinematics of the mirror-mounted MBot Classic (docs/protocol.md §4; report eqs. 2-3 and 7-8).
//
// Wheel speeds here are in the MOTOR frame, as the firmware and MBOT_MOTOR_VEL carry them: the
// wheels are mirror-mounted, so driving forward turns the left motor positive and the right
// motor negative. With wl, wr the forward-positive wheel speeds of the report,
//   left_motor = wl,  right_motor = -wr.
#include "firmware/control/geometry.hpp"

namespace botlab::firmware {

struct BodyTwist {
  double vx = 0.0;  // m/s forward
  double wz = 0.0;  // rad/s counter-clockwise
};

struct WheelSpeeds {
  double left = 0.0;   // rad/s, motor frame (+ = forward)
  double right = 0.0;  // rad/s, motor frame (+ = backward: mirror-mounted)
};

/// Eqs. 7-8: wR = (v + b/2 w) / r, wL = (v - b/2 w) / r, then to the motor frame.
WheelSpeeds body_to_wheels(const BodyTwist& twist, const Geometry& g);

/// Eqs. 2-3: v = r (wL + wR) / 2, w = r (wR - wL) / b, from motor-frame speeds.
BodyTwist wheels_to_body(const WheelSpeeds& wheels, const Geometry& g);

/// Encoder ticks to wheel angle (rad), in whichever frame the ticks are in.
inline double ticks_to_radians(double ticks, const Geometry& g) {
  return ticks * (2.0 * 3.14159265358979323846) / g.encoder_ticks_per_rev;
}

}  // namespace botlab::firmware
