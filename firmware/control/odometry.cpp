#include "firmware/control/odometry.hpp"

#include <cmath>

namespace botlab::firmware {

double wrap_pi(double a) {
  constexpr double kPi = 3.14159265358979323846;
  if (!std::isfinite(a)) return 0.0;
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

void Odometry::update(double vx, double wz_encoders, double gyro_dtheta, bool gyro_valid, double dt) {
  if (!(dt > 0.0) || !std::isfinite(vx) || !std::isfinite(wz_encoders)) return;
  const double dtheta_odom = wz_encoders * dt;
  double dtheta = dtheta_odom;
  if (use_gyro_ && gyro_valid && std::isfinite(gyro_dtheta)) {
    const double diff = gyro_dtheta - dtheta_odom;  // eq. 5
    if (std::abs(diff) > threshold_) {              // eq. 6
      dtheta = gyro_dtheta;
      ++gyro_ticks_;
    }
  }
  const double mid = pose_.theta + 0.5 * dtheta;
  pose_.x += vx * std::cos(mid) * dt;  // eq. 4
  pose_.y += vx * std::sin(mid) * dt;
  pose_.theta = wrap_pi(pose_.theta + dtheta);
}

}  // namespace botlab::firmware
