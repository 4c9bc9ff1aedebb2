#pragma once
// Drifting odometry for logs whose poses are exact (corrected CARMEN logs, simulated truth): the
// motion between consecutive poses, in the frame of the first, is distorted and integrated again:
//   translation  (dx, dy) * (1 + scale_bias + n_t),  n_t ~ N(0, translation_noise)
//   heading      dtheta + s * (heading_bias + n_h),  n_h ~ N(0, heading_noise), s = step length (m)
// so translation errs by a share of each step and heading by an angle per metre driven (the
// noise is drawn per step; its std dev grows with the step). I/O-free, deterministic per seed.
#include <cstdint>
#include <vector>

#include "common/pose2d.hpp"

namespace botlab::logtools {

struct DriftModel {
  double translation_noise = 0.05;  // std dev as a share of each step's translation
  double scale_bias = 0.02;         // odometry reads this share long
  double heading_noise = 0.043633231299858237;  // rad per m of the step (2.5 deg/m)
  double heading_bias = 0.0043633231299858237;  // rad per m (0.25 deg/m)
  uint64_t seed = 1;
};

/// Odometry poses, one per input pose; the first equals the first input pose.
std::vector<Pose2D> drift_odometry(const std::vector<Pose2D>& poses, const DriftModel& model);

}  // namespace botlab::logtools
