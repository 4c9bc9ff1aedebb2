#include "sim/lidar.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace botlab::sim {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

LidarSim::LidarSim(const LidarParams& params, const Pose2D& mount, int64_t start_utime)
    : params_(params), mount_(mount), start_utime_(start_utime), last_time_(start_utime),
      rng_(static_cast<uint64_t>(params.seed)) {
  if (!(params.rotation_hz > 0.0) || !(params.sample_rate > params.rotation_hz) || params.keep_every < 1 ||
      !(params.min_range >= 0.0) || !(params.max_range > params.min_range) || !(params.range_noise_std >= 0.0) ||
      !(params.range_noise_fraction >= 0.0) || !(params.range_resolution >= 0.0) ||
      !(params.dropout_probability >= 0.0 && params.dropout_probability <= 1.0)) {
    throw std::invalid_argument(
        "lidar parameters: need rotation_hz > 0, sample_rate > rotation_hz, keep_every >= 1, "
        "0 <= min_range < max_range, non-negative noise and resolution, dropout in [0, 1]");
  }
}

int64_t LidarSim::sample_time(int64_t k) const {
  return start_utime_ + static_cast<int64_t>(std::llround(static_cast<double>(k) * 1e6 / params_.sample_rate));
}

double LidarSim::measure(const Pose2D& robot, double theta, const World& world) {
  const Pose2D sensor = compose(robot, mount_);
  const std::optional<double> hit = world.cast(sensor.x, sensor.y, sensor.theta + theta, params_.max_range + 1.0);
  if (!hit) return 0.0;
  double r = *hit;
  const double sigma = params_.range_noise_std + params_.range_noise_fraction * r;
  if (sigma > 0.0) r += rng_.normal(0.0, sigma);
  if (params_.range_resolution > 0.0) r = std::round(r / params_.range_resolution) * params_.range_resolution;
  if (r < params_.min_range || r > params_.max_range) return 0.0;
  return r;
}

std::vector<mbot_lcm_msgs::lidar_t> LidarSim::advance(int64_t to_utime, const PoseAt& pose_at, const World& world) {
  std::vector<mbot_lcm_msgs::lidar_t> done;
  const int keep = params_.full_rays ? 1 : params_.keep_every;
  for (;;) {
    const int64_t t = sample_time(sample_index_);
    if (t > to_utime) break;
    // Head angle at t: one revolution every 1/rotation_hz s, counter-clockwise from 0.
    const double turns = static_cast<double>(t - start_utime_) * 1e-6 * params_.rotation_hz;
    const int64_t revolution = static_cast<int64_t>(std::floor(turns));
    if (revolution != revolution_) {
      if (current_.num_ranges > 0) {
        current_.utime = last_time_;
        done.push_back(std::move(current_));
      }
      current_ = mbot_lcm_msgs::lidar_t{};
      revolution_ = revolution;
      in_scan_index_ = 0;
    }
    if (in_scan_index_ % keep == 0) {
      const double theta = (turns - static_cast<double>(revolution)) * kTwoPi;
      // Same seed and trajectory give the same draws, so scans are reproducible.
      const bool dropped = rng_.bernoulli(params_.dropout_probability);
      double range = measure(pose_at(t), theta, world);
      if (dropped) range = 0.0;
      current_.ranges.push_back(static_cast<float>(range));
      current_.thetas.push_back(static_cast<float>(theta));
      current_.times.push_back(t);
      current_.intensities.push_back(range > 0.0 ? 47.0f : 0.0f);
      current_.num_ranges = static_cast<int32_t>(current_.ranges.size());
    }
    ++in_scan_index_;
    last_time_ = t;
    ++sample_index_;
  }
  return done;
}

}  // namespace botlab::sim
