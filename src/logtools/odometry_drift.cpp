#include "logtools/odometry_drift.hpp"

#include "common/random.hpp"

#include <cmath>

namespace botlab::logtools {

std::vector<Pose2D> drift_odometry(const std::vector<Pose2D>& poses, const DriftModel& model) {
  std::vector<Pose2D> out;
  if (poses.empty()) return out;
  out.reserve(poses.size());
  out.push_back(poses.front());
  Rng rng(model.seed);
  for (size_t i = 1; i < poses.size(); ++i) {
    const Pose2D d = relative(poses[i - 1], poses[i]);
    const double s = std::hypot(d.x, d.y);
    const double k = 1.0 + model.scale_bias + model.translation_noise * rng.normal();
    const double dtheta = d.theta + s * (model.heading_bias + model.heading_noise * rng.normal());
    out.push_back(compose(out.back(), {d.x * k, d.y * k, dtheta}));
  }
  return out;
}

}  // namespace botlab::logtools
