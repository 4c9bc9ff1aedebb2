#pragma once
// The lidar is blind closer than its minimum range (0.15 m on the MBot's RPLidar, 4.75 cm beyond
// the 0.1025 m footprint): a post the robot drives up to, or passes close by, drops out of the
// scans just when it matters, and the safety layer would let the robot push into it (measured in
// closed loop: a 24 s scrape against a post). BlindRingMemory keeps the close points of recent
// scans in the odometry frame and gives back those now inside the blind ring, in the robot frame
// at the current odometry pose, to be checked with the current scan. Points the lidar can see
// again (outside the ring) come from the current scan only; remembered ones expire after keep_s.
#include <cstdint>
#include <deque>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"

namespace botlab::motion {

struct BlindRingParams {
  bool enabled = true;
  double blind_range = 0.15;      // m from the lidar: the lidar's minimum range
  double remember_within = 0.4;   // m from the lidar: points of a scan closer than this are kept
  double keep_s = 3.0;            // s a remembered point counts

  template <class V>
  void visit(V& v) {
    v("enabled", enabled, "remember close scan points that enter the lidar's blind ring");
    v("blind_range", blind_range, "m; the lidar sees nothing closer (its minimum range)");
    v("remember_within", remember_within, "m; scan points closer to the lidar than this are remembered");
    v("keep_s", keep_s, "s a remembered point counts");
  }
};

class BlindRingMemory {
 public:
  /// `lidar`: the lidar's mount in the robot frame.
  BlindRingMemory(const BlindRingParams& params, const Pose2D& lidar);

  /// A scan's points (robot frame) taken at odometry pose `odometry`, at time `utime` (µs).
  void add_scan(const std::vector<Point2>& points, const Pose2D& odometry, int64_t utime);
  /// The remembered points that now lie inside the blind ring, in the robot frame at `odometry`.
  std::vector<Point2> blind_points(const Pose2D& odometry, int64_t now) const;
  size_t size() const { return points_.size(); }

 private:
  struct Remembered {
    Point2 world;  // odometry frame
    int64_t utime;
  };
  BlindRingParams params_;
  Pose2D lidar_;
  std::deque<Remembered> points_;  // oldest first
};

}  // namespace botlab::motion
