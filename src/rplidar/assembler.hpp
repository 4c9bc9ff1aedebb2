#pragma once
// Nodes to LIDAR messages (lidar_t), one per revolution, as the MBot's rplidar driver publishes
// them (docs/protocol.md):
//  - thetas counter-clockwise in radians, [0, 2π), in the lidar frame: theta = 2π − the A1's
//    clockwise angle (+ angle_offset). The A1 turns clockwise, so in acquisition order the thetas
//    descend. order "time" (default) keeps acquisition order, so times ascend (what botlab's
//    SLAM needs to place every ray at its own pose); order "theta" sorts by ascending theta as
//    the MBot's driver does, each ray keeping its own time (times then descend).
//  - ranges in metres, 0 = no return (distance 0 or quality 0); intensities = the node's quality.
//  - times: per ray, spread linearly by node index between the host times at which this
//    revolution's start node and the next one arrived; utime = the latest ray time.
//  - every keep_every-th node of the revolution (in acquisition order) is kept.
// The nodes before the first start flag (a partial revolution) are dropped and counted.
#include <mbot_lcm_msgs/lidar_t.hpp>

#include <cstdint>
#include <optional>
#include <vector>

#include "rplidar/params.hpp"
#include "rplidar/protocol.hpp"

namespace botlab::rplidar {

struct AssemblerStats {
  uint64_t revolutions = 0;
  uint64_t dropped_partial = 0;  // before the first start flag, or after a restart
  uint64_t dropped_short = 0;    // fewer than min_nodes
  uint64_t dropped_long = 0;     // more than max_nodes
};

class RevolutionAssembler {
 public:
  explicit RevolutionAssembler(const RplidarParams& params);
  /// Adds a node that arrived at host time `utime` (µs). Returns the finished revolution when
  /// `node` starts the next one.
  std::optional<mbot_lcm_msgs::lidar_t> add(const RawNode& node, int64_t utime);
  /// Forget the current revolution (the scan was restarted).
  void reset();
  const AssemblerStats& stats() const { return stats_; }

 private:
  mbot_lcm_msgs::lidar_t build(int64_t end_utime) const;
  RplidarParams params_;
  bool by_theta_ = false;
  bool started_ = false;
  int64_t start_utime_ = 0;
  std::vector<RawNode> nodes_;
  AssemblerStats stats_;
};

}  // namespace botlab::rplidar
