#pragma once
// Stuck detection without I/O: the wheels turn (odometry moves) while the gyro and the LIDAR scans
// show no motion, as when the robot is pinned against a wall. Over the last window_s the odometry
// moved at least min_odometry_distance (or turned min_odometry_rotation); the scan at the window's
// start is compared with the newest under two hypotheses: "did not move" (as it is) and "moved as
// the odometry says" (moved by the odometry's motion). Under each, the share of new points within
// inlier_distance of an old point is f_still and f_moved. The scans show no motion when the scene
// repeats (f_still >= min_still_inliers) and fits standing still clearly better (f_still - f_moved
// >= min_evidence); newly seen space lowers both alike. (A featureless corridor fits both
// hypotheses alike and never counts as stuck: the lidar cannot tell there.) When the odometry turned, the gyro must also have turned less than max_gyro_fraction of
// it. Then the robot is stuck: the caller stops it for hold_s (stop_active) and reports; the
// histories start over.
#include <cstdint>
#include <deque>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"

namespace botlab::motion {

struct StuckParams {
  bool enabled = true;
  double window_s = 1.5;
  double min_odometry_distance = 0.15;  // m
  double min_odometry_rotation = 0.6;   // rad
  double inlier_distance = 0.03;        // m
  double min_still_inliers = 0.8;       // share of new points that fit "did not move"
  double min_evidence = 0.25;           // f_still - f_moved at least this
  double max_gyro_fraction = 0.25;
  double hold_s = 2.0;                  // s the robot is stopped after a detection

  template <class V>
  void visit(V& v) {
    v("enabled", enabled, "detect wheels turning while the gyro and LIDAR show no motion");
    v("window_s", window_s, "s of history compared");
    v("min_odometry_distance", min_odometry_distance, "m the odometry must move in the window to judge");
    v("min_odometry_rotation", min_odometry_rotation, "rad the odometry must turn in the window to judge");
    v("inlier_distance", inlier_distance, "m; a new scan point this near an old one fits");
    v("min_still_inliers", min_still_inliers, "share of new points fitting 'did not move' needed for 'no motion'");
    v("min_evidence", min_evidence, "share fitting 'did not move' minus share fitting 'moved as odometry says' needed");
    v("max_gyro_fraction", max_gyro_fraction, "gyro turn below this fraction of the odometry's = no rotation");
    v("hold_s", hold_s, "s the robot is held stopped after stuck is detected");
  }
};

class StuckDetector {
 public:
  explicit StuckDetector(const StuckParams& params = {});

  void on_odometry(const Pose2D& pose, int64_t utime);
  /// Body turn rate about z (rad/s) at utime.
  void on_gyro(double wz, int64_t utime);
  /// A scan (robot-frame points) taken at utime. Returns true when this scan makes the robot
  /// stuck (a new detection).
  bool on_scan(const std::vector<Point2>& points, int64_t utime);

  /// True while the robot should be held stopped (within hold_s of the last detection).
  bool stop_active(int64_t utime) const;
  int64_t detections() const { return detections_; }
  /// The figures of the last judged window (for the log).
  double last_odometry_distance() const { return last_odom_distance_; }
  /// f_still - f_moved and f_still of the last judged window.
  double last_evidence() const { return last_evidence_; }
  double last_still_inliers() const { return last_still_; }

  /// Share of `now` within `tolerance` of a point of `before` moved by `motion` (the robot's
  /// motion between the two scans, in the first scan's frame); -1 when either has fewer than 20
  /// points.
  static double inlier_share(const std::vector<Point2>& before, const std::vector<Point2>& now, const Pose2D& motion,
                             double tolerance);

 private:
  void reset();
  StuckParams params_;
  struct Odom { int64_t t; Pose2D p; double path; double turn; };
  struct Gyro { int64_t t; double angle; };
  struct Scan { int64_t t; std::vector<Point2> points; };
  std::deque<Odom> odom_;
  std::deque<Gyro> gyro_;
  std::deque<Scan> scans_;
  int64_t hold_until_ = -1;
  int64_t detections_ = 0;
  double last_odom_distance_ = 0.0;
  double last_evidence_ = 0.0;
  double last_still_ = 0.0;
};

}  // namespace botlab::motion
