#include "sim/rplidar_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string_view>

namespace botlab::sim {

using namespace botlab::rplidar;

RplidarEmulator::RplidarEmulator(const LidarParams& lidar, const RplidarEmulatorParams& params, const Pose2D& mount,
                                 int64_t start_utime)
    : lidar_(lidar), params_(params), caster_(lidar, mount, start_utime), start_utime_(start_utime),
      rng_(static_cast<uint64_t>(lidar.seed) ^ 0x5EED0A1ULL) {
  if (!(params.sample_rate > lidar.rotation_hz)) {
    throw std::invalid_argument("RPLidar emulator: sample rate must exceed the rotation rate");
  }
}

int64_t RplidarEmulator::sample_time(int64_t k) const {
  return start_utime_ + static_cast<int64_t>(std::llround(static_cast<double>(k) * 1e6 / params_.sample_rate));
}

void RplidarEmulator::receive(const uint8_t* data, std::size_t n) {
  pending_.clear();
  requests_.feed(data, n, pending_);
  for (const Request& r : pending_) {
    ++stats_.requests;
    switch (static_cast<Command>(r.command)) {
      case Command::kStop:
        scanning_ = false;
        break;
      case Command::kReset: {
        scanning_ = false;
        ++stats_.resets;
        constexpr std::string_view kBanner = "RP LIDAR System.\r\nFirmware Ver 1.29 - rtm, HW Ver 7\r\nModel: 18\r\n";
        out_.insert(out_.end(), kBanner.begin(), kBanner.end());
        break;
      }
      case Command::kGetHealth:
        emit(encode_descriptor(health_descriptor()));
        emit(encode_health(params_.health));
        break;
      case Command::kGetInfo:
        emit(encode_descriptor(info_descriptor()));
        emit(encode_info(params_.info));
        break;
      case Command::kScan:
      case Command::kForceScan:
        // A lidar in the error state does not scan (it needs a RESET).
        if (params_.health.status == HealthStatus::kError) break;
        emit(encode_descriptor(scan_descriptor()));
        scanning_ = true;  // the head keeps turning: the first start flag comes at the next 0°
        ++stats_.scans_started;
        break;
      default:
        break;  // unsupported requests (express scan, ...) get no answer, as on an A1 without them
    }
  }
}

void RplidarEmulator::advance(int64_t to_utime, const PoseAt& pose_at, const World& world) {
  for (;; ++next_sample_) {
    const int64_t t = sample_time(next_sample_);
    if (t > to_utime) break;
    const double turns = static_cast<double>(t - start_utime_) * 1e-6 * lidar_.rotation_hz;
    const auto revolution = static_cast<int64_t>(std::floor(turns));
    const double clockwise = (turns - static_cast<double>(revolution)) * 2.0 * std::numbers::pi;
    if (!scanning_) {
      revolution_ = revolution;
      continue;
    }
    const bool start = revolution != revolution_;
    revolution_ = revolution;
    const double theta = clockwise > 0.0 ? 2.0 * std::numbers::pi - clockwise : 0.0;
    double range = caster_.measure(pose_at(t), theta, world);
    if (rng_.bernoulli(lidar_.dropout_probability)) range = 0.0;
    RawNode node;
    node.start = start;
    node.angle_q6 = angle_q6_from_ccw(theta);
    node.distance_q2 = static_cast<uint16_t>(std::clamp(std::lround(range * 4000.0), 0L, 65535L));
    node.quality = node.distance_q2 > 0 ? 47 : 0;
    emit(encode_node(node));
    ++stats_.nodes_sent;
  }
}

}  // namespace botlab::sim
