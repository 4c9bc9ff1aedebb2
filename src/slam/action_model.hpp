#pragma once
// Odometry action model (report eqs. 21-29, Table I): the motion between two odometry poses is
// split into rot1, trans, rot2; each particle samples them with standard deviations
// k1|rot1|, k2|trans|, k1|rot2|. Driving backwards is recognised (the heading of travel is
// opposite to the robot heading): rot1 is then measured against the reversed direction and
// trans is negative, so a reversing robot does not sample two half-turns. Beyond the report:
// floors on the standard deviations and an optional isotropic position noise (sigma_xy) for
// robots whose odometry errs sideways (e.g. a lidar off the rotation centre).

#include "common/pose2d.hpp"
#include "common/random.hpp"
#include "slam/slam_params.hpp"

namespace botlab::slam {

struct MotionDelta {
  double rot1 = 0.0;
  double trans = 0.0;  // negative when driving backwards
  double rot2 = 0.0;
};

/// Decomposes the motion from odometry pose a to b (angles wrapped to (-pi, pi]).
MotionDelta decompose_motion(const Pose2D& a, const Pose2D& b);

/// Applies a (possibly noisy) delta to a pose (eqs. 24-26).
Pose2D apply_motion(const Pose2D& pose, const MotionDelta& d);

class ActionModel {
 public:
  explicit ActionModel(const ActionModelParams& params);

  /// Feeds a new odometry pose. Returns true when the motion since the last accepted pose
  /// exceeds min_dist or min_theta (the filter should then update); the first call only
  /// initialises and returns false.
  bool update_odometry(const Pose2D& odometry);
  /// Forgets the reference odometry pose.
  void reset();

  const MotionDelta& delta() const { return delta_; }
  /// Samples a new pose for one particle from eqs. 27-29.
  Pose2D sample(const Pose2D& pose, Rng& rng) const {
    MotionDelta noisy;
    noisy.rot1 = delta_.rot1 + sigma_rot1_ * rng.normal();
    noisy.trans = delta_.trans + sigma_trans_ * rng.normal();
    noisy.rot2 = delta_.rot2 + sigma_rot2_ * rng.normal();
    Pose2D out = apply_motion(pose, noisy);
    if (params_.sigma_xy > 0.0) {
      out.x += params_.sigma_xy * rng.normal();
      out.y += params_.sigma_xy * rng.normal();
    }
    return out;
  }
  double sigma_rot1() const { return sigma_rot1_; }
  double sigma_trans() const { return sigma_trans_; }
  double sigma_rot2() const { return sigma_rot2_; }
  bool initialised() const { return initialised_; }
  const Pose2D& reference() const { return last_; }

 private:
  ActionModelParams params_;
  bool initialised_ = false;
  Pose2D last_;
  MotionDelta delta_;
  double sigma_rot1_ = 0.0, sigma_trans_ = 0.0, sigma_rot2_ = 0.0;
};

}  // namespace botlab::slam
