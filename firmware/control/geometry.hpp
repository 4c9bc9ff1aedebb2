#pragma once
// Plain-number geometry of a differential-drive MBot as the firmware needs it. The library takes
// numbers only; host programs fill this from botlab::default_robot_model() (see
// firmware/host/robot_geometry.hpp), the Pico from its compile-time constants.
#include <cstdint>

namespace botlab::firmware {

/// Motor slots of the MBot Classic board (as on the real Pico firmware): 0 left, 1 right, 2 unused.
inline constexpr int kLeft = 0;
inline constexpr int kRight = 1;
inline constexpr int kNumMotorSlots = 3;
inline constexpr int kNumDriveMotors = 2;

struct Geometry {
  double wheel_radius = 0.04185;            // m
  double track_width = 0.15572;             // m, between the wheel centres
  double encoder_ticks_per_rev = 3744.0;    // encoder counts per wheel revolution (48 x gear 78)
  double half_track() const { return 0.5 * track_width; }
};

}  // namespace botlab::firmware
