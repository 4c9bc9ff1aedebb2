#pragma once
// The RPLidar A1 as its serial line shows it (docs/protocol.md), for the real rplidar_driver to
// talk to through a pseudo-terminal (mbot_sim --lidar-pty PATH). It answers STOP, RESET (then
// prints a boot banner, as the real one does), GET_INFO, GET_HEALTH and SCAN, and while scanning
// streams one 5-byte node per sample. The head turns clockwise, as the A1's does: sample k is taken
// at clockwise angle 360° · frac(k · rotation_hz / sample_rate), counter-clockwise lidar-frame
// theta = 2π − that, cast from the robot pose at the sample's own time with the lidar model's
// noise, quantisation and drop-outs (sim/lidar.hpp). The start flag marks the first sample of each
// revolution. I/O-free: bytes in, bytes out.
#include <cstdint>
#include <vector>

#include "common/pose2d.hpp"
#include "rplidar/decoder.hpp"
#include "rplidar/protocol.hpp"
#include "sim/lidar.hpp"
#include "common/random.hpp"
#include "sim/world.hpp"

namespace botlab::sim {

struct RplidarEmulatorParams {
  double sample_rate = 2000.0;  // the A1's standard scan; 115200 baud carries at most ~2300 nodes/s
  rplidar::Health health{};     // what GET_HEALTH answers
  rplidar::DeviceInfo info{0x18, 29, 1, 7, {0x42, 0x4F, 0x54, 0x4C, 0x41, 0x42}};
};

struct RplidarEmulatorStats {
  uint64_t requests = 0;
  uint64_t nodes_sent = 0;
  uint64_t scans_started = 0;
  uint64_t resets = 0;
};

class RplidarEmulator {
 public:
  /// Rotation rate, range limits, noise and seed come from `lidar`. Throws std::invalid_argument.
  RplidarEmulator(const LidarParams& lidar, const RplidarEmulatorParams& params, const Pose2D& mount,
                  int64_t start_utime);
  /// Bytes the host wrote.
  void receive(const uint8_t* data, std::size_t n);
  /// Turns the head up to `to_utime`; while scanning, the samples become nodes in output().
  void advance(int64_t to_utime, const PoseAt& pose_at, const World& world);
  /// Bytes for the host; the caller clears what it has written.
  std::vector<uint8_t>& output() { return out_; }
  bool scanning() const { return scanning_; }
  const RplidarEmulatorStats& stats() const { return stats_; }
  const rplidar::RequestStats& request_stats() const { return requests_.stats(); }

 private:
  template <std::size_t N>
  void emit(const std::array<uint8_t, N>& bytes) {
    out_.insert(out_.end(), bytes.begin(), bytes.end());
  }
  int64_t sample_time(int64_t k) const;
  LidarParams lidar_;
  RplidarEmulatorParams params_;
  LidarSim caster_;  // range model only (noise, quantisation, limits)
  int64_t start_utime_;
  int64_t next_sample_ = 0;
  int64_t revolution_ = -1;
  bool scanning_ = false;
  Rng rng_;
  rplidar::RequestDecoder requests_;
  std::vector<rplidar::Request> pending_;
  std::vector<uint8_t> out_;
  RplidarEmulatorStats stats_;
};

}  // namespace botlab::sim
