#pragma once
// A simulated Slamtec RPLidar A1 as the MBot's driver publishes it. The head spins at
// rotation_hz and takes sample_rate samples per second; each sample is cast from the robot pose at
// its own time (so a moving robot skews the scan as a real one does), gets range noise,
// quantisation and random drop-outs, and reads 0 for no return or outside [min_range, max_range].
// A scan is one revolution; the driver keeps every keep_every-th sample (all with full_rays).
// Published like the driver (docs/protocol.md §4): thetas counter-clockwise, ascending in [0, 2π) in
// the lidar frame; times[i] the sample's own time, utime the time of the revolution's last sample.
// The simulated head turns counter-clockwise so that ascending thetas have ascending, exact times
// (the real A1 turns clockwise and its driver stamps times in array order).
#include <mbot_lcm_msgs/lidar_t.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "common/pose2d.hpp"
#include "common/random.hpp"
#include "sim/world.hpp"

namespace botlab::sim {

struct LidarParams {
  double rotation_hz = 7.0;
  double sample_rate = 8000.0;  // samples per second
  int keep_every = 4;           // the driver's stride: keep every 4th sample
  bool full_rays = false;       // keep every sample
  double min_range = 0.15;      // m
  double max_range = 12.0;      // m
  double range_noise_std = 0.005;       // m, constant part of the range noise
  double range_noise_fraction = 0.005;  // extra noise std per metre of range
  double range_resolution = 0.00025;    // m (the A1 reports quarter millimetres); 0 = none
  double dropout_probability = 0.01;    // chance that a sample reads 0
  int64_t seed = 7;

  template <class V>
  void visit(V& v) {
    v("rotation_hz", rotation_hz, "head rotation rate (Hz), one scan per revolution");
    v("sample_rate", sample_rate, "samples per second");
    v("keep_every", keep_every, "keep every N-th sample (the driver's stride)");
    v("full_rays", full_rays, "keep every sample");
    v("min_range", min_range, "shortest range returned (m); closer reads 0");
    v("max_range", max_range, "longest range returned (m); farther reads 0");
    v("range_noise_std", range_noise_std, "range noise standard deviation (m)");
    v("range_noise_fraction", range_noise_fraction, "additional noise std per metre of range");
    v("range_resolution", range_resolution, "range quantisation step (m), 0 = none");
    v("dropout_probability", dropout_probability, "probability that a sample has no return");
    v("seed", seed, "noise random seed");
  }
};

/// Where the robot was at a given time (the simulator interpolates its exact trajectory).
using PoseAt = std::function<Pose2D(int64_t utime)>;

class LidarSim {
 public:
  /// `mount`: lidar frame in the robot base frame. Throws std::invalid_argument on bad params.
  LidarSim(const LidarParams& params, const Pose2D& mount, int64_t start_utime);

  /// Takes every sample with time in (last call, to_utime], casting it from pose_at(its time),
  /// and returns the scans completed on the way (at most one per revolution).
  std::vector<mbot_lcm_msgs::lidar_t> advance(int64_t to_utime, const PoseAt& pose_at, const World& world);

  /// The range a sample at `utime` and lidar-frame angle `theta` measures (before dropping).
  double measure(const Pose2D& robot, double theta, const World& world);

  const LidarParams& params() const { return params_; }
  int64_t samples_taken() const { return sample_index_; }

 private:
  int64_t sample_time(int64_t k) const;
  LidarParams params_;
  Pose2D mount_;
  int64_t start_utime_;
  int64_t sample_index_ = 0;   // next sample
  int64_t revolution_ = 0;     // revolution the current scan belongs to
  int64_t in_scan_index_ = 0;  // samples so far in this revolution
  int64_t last_time_ = 0;
  Rng rng_;
  mbot_lcm_msgs::lidar_t current_;
};

}  // namespace botlab::sim
