#include <gtest/gtest.h>

#include "common/robot_model.hpp"
#include "firmware/control/kinematics.hpp"

using namespace botlab::firmware;

namespace {
Geometry model_geometry() {
  const auto& m = botlab::default_robot_model();
  Geometry g;
  g.wheel_radius = m.wheel_radius;
  g.track_width = m.track_width;
  return g;
}
}  // namespace

TEST(Kinematics, ForwardTurnsLeftMotorPositiveRightNegative) {
  const Geometry g = model_geometry();
  const WheelSpeeds w = body_to_wheels({0.25, 0.0}, g);
  EXPECT_NEAR(w.left, 0.25 / g.wheel_radius, 1e-12);
  EXPECT_NEAR(w.right, -0.25 / g.wheel_radius, 1e-12);
}

TEST(Kinematics, CounterClockwiseTurnSpinsBothMotorsNegative) {
  const Geometry g = model_geometry();
  const WheelSpeeds w = body_to_wheels({0.0, 1.0}, g);
  EXPECT_NEAR(w.left, -g.half_track() / g.wheel_radius, 1e-12);  // left wheel backward
  EXPECT_NEAR(w.right, -g.half_track() / g.wheel_radius, 1e-12);  // right wheel forward = motor negative
}

TEST(Kinematics, RoundTripMatchesEquations2And3) {
  const Geometry g = model_geometry();
  for (double v : {-0.4, 0.0, 0.25, 0.5})
    for (double w : {-2.0, 0.0, 0.5, 3.0}) {
      const BodyTwist t = wheels_to_body(body_to_wheels({v, w}, g), g);
      EXPECT_NEAR(t.vx, v, 1e-12);
      EXPECT_NEAR(t.wz, w, 1e-12);
    }
  // eq. 3 directly: wR forward 10, wL forward 5 -> w = r (10 - 5) / b.
  const BodyTwist t = wheels_to_body(WheelSpeeds{5.0, -10.0}, g);
  EXPECT_NEAR(t.wz, g.wheel_radius * 5.0 / g.track_width, 1e-12);
  EXPECT_NEAR(t.vx, g.wheel_radius * 7.5, 1e-12);
}

TEST(Kinematics, TicksToRadians) {
  Geometry g;
  EXPECT_NEAR(ticks_to_radians(3744.0, g), 2.0 * 3.14159265358979323846, 1e-12);
}
