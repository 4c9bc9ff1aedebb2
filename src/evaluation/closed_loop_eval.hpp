#pragma once
// Evaluation of a closed-loop exploration run without I/O: how much of
// the world's reachable free space the final SLAM map has explored, where the robot ended up
// relative to home (ground truth), and how long it took, all from the run's LCM events.
//
// Reachable free space: the ground-truth cells that are free (log-odds < 0) and 4-connected to the
// start cell through free cells. A reachable cell counts as explored when the SLAM map at its
// centre is free (log-odds < 0); "observed" also counts cells the SLAM map marks occupied (a wall
// drawn a little thick). The share that is checked against the target is the explored one.
#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/lcm_log.hpp"
#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"

namespace botlab::evaluation {

class EvaluationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Mask (index y*width + x) of the ground-truth free cells 4-connected to `start`. Throws
/// EvaluationError if `start` is outside the grid or not free.
std::vector<uint8_t> reachable_free_space(const OccupancyGrid& truth, Point2 start);

struct Coverage {
  int64_t reachable_cells = 0;  // ground-truth cells reachable from the start
  int64_t explored_cells = 0;   // of those, free in the SLAM map
  int64_t observed_cells = 0;   // of those, known (free or occupied) in the SLAM map
  double reachable_area_m2 = 0.0;
  double explored_share = 0.0;  // explored_cells / reachable_cells
  double observed_share = 0.0;
};

/// Compares the SLAM map with the ground truth cell by cell (at the ground truth's cell centres;
/// the two grids may differ in origin, size and resolution; outside the SLAM map is unknown).
Coverage compute_coverage(const OccupancyGrid& truth, Point2 start, const OccupancyGrid& slam_map);

/// What a run's log says, gathered in one pass over its events.
struct RunSummary {
  int64_t events = 0;
  std::map<std::string, int64_t> channel_counts;
  int64_t decode_failures = 0;
  int64_t first_event_us = -1;       // log timestamps (receive time)
  int64_t last_event_us = -1;
  int64_t exploring_us = -1;         // first EXPLORATION_STATUS in EXPLORING_MAP
  int64_t returning_us = -1;         // first EXPLORATION_STATUS in RETURNING_HOME
  int64_t completed_us = -1;         // first EXPLORATION_STATUS in COMPLETED_EXPLORATION
  int64_t failed_us = -1;            // first EXPLORATION_STATUS in FAILED_EXPLORATION
  int last_state = -1;               // state of the last EXPLORATION_STATUS (-1: none)
  int64_t paths_sent = 0;            // CONTROLLER_PATH messages (re-sends included)
  int64_t paths_confirmed = 0;       // MSG_CONFIRM for CONTROLLER_PATH
  int64_t slam_maps = 0;
  std::optional<OccupancyGrid> final_map;  // the last decodable SLAM_MAP
  std::vector<StampedPose> true_path;      // TRUE_POSE (every path_stride-th; utime from the message)
  std::vector<StampedPose> slam_path;      // SLAM_POSE (every path_stride-th)
  std::optional<StampedPose> last_true, last_slam;  // the latest of each
  std::optional<StampedPose> true_at_completed;     // the first TRUE_POSE logged after COMPLETED
  // The maze explorer's second part: the robot moved by the simulator (SIM_TELEPORT), SLAM
  // relocalizing, then the drive home.
  int64_t teleported_us = -1;                       // first SIM_TELEPORT
  std::optional<StampedPose> true_before_teleport;  // the last TRUE_POSE before it
  std::optional<Pose2D> teleport_target;
  int64_t reloc_returning_us = -1;   // first EXPLORATION_STATUS in RETURNING_HOME after the teleport
  int64_t reloc_completed_us = -1;   // first EXPLORATION_STATUS in COMPLETED after the teleport
  bool teleported() const { return teleported_us >= 0; }
  /// Whether SLAM was relocalizing at `utime`: from the teleport until the drive home started.
  /// The window opens just after the last TRUE_POSE before the teleport: between it and the next
  /// one the truth is interpolated across the jump, so a SLAM pose stamped there would be judged
  /// against a place the robot never was (seen: 1.17 m "SLAM error" in a run whose SLAM was 10 cm
  /// off at worst).
  bool relocalizing_at(int64_t utime) const {
    if (!teleported()) return false;
    const int64_t from = true_before_teleport ? std::min(true_before_teleport->utime + 1, teleported_us) : teleported_us;
    return utime >= from && (reloc_returning_us < 0 || utime < reloc_returning_us);
  }

  bool completed() const { return completed_us >= 0; }
  bool failed() const { return failed_us >= 0; }
};

/// Accumulates a RunSummary from log events (or live messages) in order.
class RunRecorder {
 public:
  /// Keeps every `path_stride`-th TRUE_POSE / SLAM_POSE (>= 1) to bound memory on long runs.
  explicit RunRecorder(int path_stride = 1);
  void add(const LogEvent& event);
  const RunSummary& summary() const { return summary_; }

 private:
  int stride_;
  int64_t true_count_ = 0, slam_count_ = 0;
  RunSummary summary_;
};

/// Reads a whole log. Throws LogError on a missing file; `truncated` is set for a cut-off log.
RunSummary summarize_log(const std::string& path, bool* truncated = nullptr, int path_stride = 1);

struct Targets {
  double min_explored_share = 0.95;
  double max_home_distance = 0.05;  // m, final TRUE_POSE to the home TRUE_POSE
};

struct RunEvaluation {
  bool completed = false;
  bool failed = false;
  Coverage coverage;
  std::optional<double> home_distance;        // m, from TRUE_POSE
  std::optional<double> home_distance_at_completed;  // m, TRUE_POSE when COMPLETED was published
  std::optional<double> slam_error_at_end;    // m, |SLAM_POSE - TRUE_POSE| at the end
  std::optional<Pose2D> home;                 // ground truth at the start
  std::optional<Pose2D> final_true_pose;
  double exploring_s = -1.0;                  // EXPLORING_MAP entered -> COMPLETED
  double total_s = -1.0;                      // first logged event -> COMPLETED
  double driven_distance = 0.0;               // m, along TRUE_POSE (not across a teleport)
  bool explored_ok = false, home_ok = false;
  bool passed() const { return completed && explored_ok && home_ok; }
};

/// The figures of a run. Home is the first TRUE_POSE (the robot stands still until exploring
/// starts; reachable space is flooded from there), the final pose the last TRUE_POSE (the robot
/// stays where it stopped after COMPLETED). Throws EvaluationError without TRUE_POSE or SLAM_MAP.
RunEvaluation evaluate_run(const RunSummary& run, const OccupancyGrid& truth, const Targets& targets = {});

}  // namespace botlab::evaluation
