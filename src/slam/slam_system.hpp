#pragma once
// The whole SLAM loop (report §II.C.3, Fig. 1) without any I/O: odometry and scans in, pose,
// particles and map out. Modes are the real mbot_slam's (slam_status_t codes):
//   kMappingOnly      poses come from outside (SLAM_POSE or TRUE_POSE of a log), only mapping
//   kActionOnly       particles follow the action model only (no sensor model), mapping
//   kLocalizationOnly particle filter on a fixed, given map
//   kFullSlam         particle filter on the map being built, mapping with the estimate
// Relocalization (report §II.E.2) is a phase of localization or full SLAM on a known map: 10,000
// particles over free space, annealed sensor model, convergence when the weighted spread falls
// below a bound; the pose is recorded and the filter continues with the normal particle count.
//
// Scans are processed at their end time t (last ray). Odometry and external poses are buffered
// and interpolated at t; ready() tells a caller whether the buffer already covers t.
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/stamp_gate.hpp"
#include "slam/action_model.hpp"
#include "slam/laser_scan.hpp"
#include "slam/mapping.hpp"
#include "slam/particle_filter.hpp"
#include "common/pose_buffer.hpp"
#include "slam/loop_closure.hpp"
#include "slam/scan_matcher.hpp"
#include "slam/sensor_model.hpp"
#include "slam/slam_params.hpp"

namespace botlab::slam {

enum class Mode : int { kInvalid = -1, kMappingOnly = 0, kActionOnly = 1, kLocalizationOnly = 2, kFullSlam = 3, kIdle = 99 };
const char* mode_name(Mode mode);

struct SlamCounters {
  int64_t scans = 0;            // scans received
  int64_t updates = 0;          // scans processed
  int64_t filter_updates = 0;   // scans that ran the particle filter
  int64_t skipped_no_pose = 0;  // no odometry / external pose near the scan's time
  int64_t skipped_out_of_order = 0;  // scan time not after the previous scan
  int64_t skipped_empty = 0;    // malformed scans (array sizes) or no usable ray
  int64_t odometry_rejected = 0;  // out-of-order, duplicate or non-finite odometry
  int64_t poses_rejected = 0;
  int64_t reinvigorations = 0;
  int64_t invalid_rays = 0;     // 0, NaN, inf or negative ranges seen
  int64_t clock_rejected = 0;   // odometry, poses and scans stamped implausibly far from the stream
  int64_t clock_resets = 0;     // confirmed new time bases (buffers cleared)
  int64_t implausible = 0;      // odometry and poses outside params.plausible (or non-finite)
  int64_t scan_matched = 0;     // scan_match: good matches used as the odometry increment
  int64_t scan_match_degenerate = 0;  // matches used only across their weak direction
  int64_t scan_match_rejected = 0;    // no pose of the window scored min_score: odometry used
  int64_t map_growths = 0;      // scans after which the map had grown (mapping.grow)
  int64_t clipped_scans = 0;    // scans with rays beyond the map that could not grow (mapping.max_size_m)
};

struct RelocalizationResult {
  bool converged = false;
  int64_t utime = 0;       // when it converged
  int64_t started = 0;     // first scan of the relocalization
  int updates = 0;
  Pose2D pose;
};

class SlamSystem {
 public:
  /// Throws std::invalid_argument on absurd parameters.
  SlamSystem(const SlamParams& params, Mode mode);

  Mode mode() const { return mode_; }
  /// Switches mode (MBOT_SYSTEM_RESET). Keeps the pose if retain_pose, else starts at the
  /// odometry pose of the next scan (or relocalizes, after request_relocalization()). Localization keeps the map (given or
  /// built so far) and fixes it; full SLAM keeps it if it was given or retain_pose; other modes,
  /// and full SLAM without retain_pose, start a new map.
  void reset(Mode mode, bool retain_pose);
  /// A known map (localization-only, or full SLAM continuing on it). Throws on an empty grid.
  void set_map(const OccupancyGrid& map);
  /// The first scan's pose. Without one SLAM starts at the odometry pose of its first scan: the
  /// map frame is the odometry frame (a new map is placed around that pose).
  void set_initial_pose(const Pose2D& pose);
  /// Resuming after a restart (slam/checkpoint.hpp): the first scan starts the filter at `pose`
  /// moved on by the odometry since `odometry_then`, i.e. in the frame of the earlier run.
  void resume_from(const Pose2D& pose, const Pose2D& odometry_then);
  /// The next scan starts a global relocalization on the current map (needs set_map first).
  void request_relocalization();

  /// arrival_utime: when the message arrived (host clock live, the log's event time in a replay);
  /// a stamp whose offset from its arrival jumps is an outlier (common/stamp_gate.hpp). Without
  /// it the stamp is trusted.
  bool add_odometry(const StampedPose& odometry, int64_t arrival_utime);
  bool add_odometry(const StampedPose& odometry) { return add_odometry(odometry, odometry.utime); }
  /// Poses used by mapping-only (SLAM_POSE or TRUE_POSE).
  bool add_external_pose(const StampedPose& pose, int64_t arrival_utime);
  bool add_external_pose(const StampedPose& pose) { return add_external_pose(pose, pose.utime); }
  /// Whether a scan that arrived at arrival_utime is stamped in line with the scans before it;
  /// false (counted as clock_rejected) for an outlier, which the caller drops.
  bool admit_scan(const LaserScan& scan, int64_t arrival_utime);

  /// True when the buffer the scan needs already reaches the scan's end time.
  bool ready(const LaserScan& scan) const;
  /// Processes a scan. Returns true if it produced a new pose.
  bool process_scan(const LaserScan& scan);

  const StampedPose& pose() const { return pose_; }
  /// The odometry pose() was estimated at (what a checkpoint stores beside it).
  const StampedPose& odometry_at_pose() const { return prev_odom_; }
  bool started() const { return started_; }
  const OccupancyGrid& map() const { return map_; }
  const std::vector<Particle>& particles() const { return filter_.particles(); }
  const SlamCounters& counters() const { return counters_; }
  double last_quality() const { return quality_; }
  bool relocalizing() const { return relocalizing_; }
  const RelocalizationResult& relocalization() const { return reloc_; }
  const SlamParams& params() const { return params_; }
  /// The pose graph (pose_graph.enabled), for reports and pictures.
  const ScanGraph& scan_graph() const { return graph_; }
  /// The last scan match (scan_match.odometry or .proposal), for diagnostics.
  const ScanMatchResult& last_match() const { return last_match_; }

 private:
  /// Matches the prepared scan from the odometry-predicted pose; sets last_match_ and matched_.
  void match_odometry(const Pose2D& odom_ref, const Pose2D& odom_cur);
  void refine_particles();
  /// pose_graph: the scan just mapped becomes a node; after an optimisation that moved the graph
  /// the front end follows its newest node and the map is drawn anew.
  void add_graph_node();
  bool graph_on() const;
  void recenter_new_map(const Pose2D& start);
  void redraw_map_from_graph();
  void start_filter(const Pose2D& pose);
  void run_filter(const LaserScan& scan, const StampedPose& odom_prev, const StampedPose& odom_cur);
  void map_scan(const LaserScan& scan, const StampedPose& prev, const StampedPose& cur);
  bool add_gated(PoseBuffer& buffer, StampGate& gate, const StampedPose& pose, int64_t arrival_utime);

  SlamParams params_;
  Mode mode_;
  OccupancyGrid map_;
  bool map_fixed_ = false;
  bool map_new_ = true;  // no scan integrated since the map was made empty
  Pose2D matched_;       // the last good scan match (degenerate: odometry along its weak axis)
  Mapper mapper_;
  ActionModel action_;
  SensorModel sensor_;
  // The scan matcher's obstacles: log-odds above scan_match.occupied_threshold (its own field when
  // that differs from the sensor model's threshold).
  ObstacleDistanceField match_field_;
  ParticleFilter filter_;
  ScanMatcher matcher_;
  ScanMatchResult last_match_;
  ScanGraph graph_;
  bool graph_owns_map_ = true;  // the map was built from the graph's scans (not given)
  bool own_match_field() const;
  void set_fields();  // both likelihood fields from the whole map
  std::vector<Point2> points_;
  PoseBuffer odometry_;
  PoseBuffer external_;
  StampGate odometry_gate_;
  StampGate external_gate_;
  StampGate scan_gate_;
  SlamCounters counters_;
  // The first scan's pose; none: the odometry pose at the first scan (the map frame starts as the
  // odometry frame, so that SLAM_POSE and MBOT_ODOMETRY agree until odometry drifts).
  std::optional<Pose2D> initial_pose_;
  std::optional<std::pair<Pose2D, Pose2D>> resume_;  // (pose, odometry then)
  bool started_ = false;
  bool reloc_requested_ = false;
  bool relocalizing_ = false;
  RelocalizationResult reloc_;
  StampedPose pose_;
  StampedPose prev_odom_;
  StampedPose filter_pose_;   // the filter's estimate at the action model's reference odometry
  int64_t last_scan_time_ = INT64_MIN;
  double quality_ = 0.0;
};

}  // namespace botlab::slam
