#pragma once
// Frontier exploration as a state machine (report II.E.1, docs/protocol.md §5), without I/O: the
// process feeds it the latest map, pose and path confirmations and publishes what it returns.
//
// INITIALIZING until the first map (with free cells around the robot) and pose (the first pose
// is home). EXPLORING_MAP: pick the
// frontier whose centroid is nearest the robot, plan to its target cell, send the path (re-sent
// every resend_period_s until the controller confirms it), drive until the pose is within
// target_tolerance of the target, scan for scan_time_s, repeat. The path is re-planned when a new
// map makes its remaining part invalid. A frontier whose target lies within revisit_radius of a
// target already scanned is exhausted (it cannot be seen better from reachable space). When no
// frontier is left (or all are exhausted): RETURNING_HOME until the robot has stopped at home
// (within home_tolerance of home, and the pose has stayed within home_still_distance and
// home_still_heading_deg for home_dwell_s), then COMPLETED. FAILED, with the reason, when frontiers remain but none can be reached (or home
// cannot be reached). Each state that finishes publishes its STATUS_COMPLETE.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"
#include "planning/astar.hpp"
#include "planning/frontiers.hpp"

namespace botlab::planning {

/// Section `exploration` of config/botlab.yaml.
struct ExplorationParams {
  double scan_time_s = 10.0;           // pause at each target to scan
  double target_tolerance = 0.1;       // m, a frontier target counts as reached within this
  double home_tolerance = 0.05;        // m, home counts as reached within this
  double resend_period_s = 1.0;        // re-send an unconfirmed path this often
  double status_period_s = 1.0;        // EXPLORATION_STATUS this often (and on every change)
  int min_frontier_cells = 4;          // smaller frontier clusters are ignored
  double max_target_to_frontier = 1.0;  // m; a frontier whose nearest reachable cell is farther is unreachable
  double revisit_radius = 0.25;        // m; a frontier whose target is this near a scanned target is exhausted
  double drive_timeout_s = 120.0;      // give up a target (re-plan home) after driving this long
  double stall_time_s = 10.0;          // a confirmed path with no progress for this long has stalled
  double stall_distance = 0.02;        // m, "no progress": the pose moved less than this
  int max_home_attempts = 5;           // re-plans home (timeouts) before FAILED
  double start_escape_radius = 0.3;    // m; a robot too close to an obstacle first drives to the nearest valid cell
  double home_dwell_s = 1.0;           // s the robot must stay still at home before COMPLETED
  double home_still_distance = 0.015;  // m; "still": the pose moved less than this during the dwell
  double home_still_heading_deg = 3.0;  // deg; and turned less than this

  template <class V>
  void visit(V& v) {
    v("scan_time_s", scan_time_s, "s to pause and scan at each frontier target");
    v("target_tolerance", target_tolerance, "m; a frontier target is reached within this distance");
    v("home_tolerance", home_tolerance, "m; home is reached within this distance");
    v("resend_period_s", resend_period_s, "s between re-sends of a path not yet confirmed on MSG_CONFIRM");
    v("status_period_s", status_period_s, "s between EXPLORATION_STATUS messages");
    v("min_frontier_cells", min_frontier_cells, "frontier clusters with fewer cells are ignored");
    v("max_target_to_frontier", max_target_to_frontier,
      "m; frontiers farther than this from any reachable cell are unreachable");
    v("revisit_radius", revisit_radius, "m; frontiers whose target is this near a scanned target are exhausted");
    v("drive_timeout_s", drive_timeout_s, "s of driving after which a target is given up (home: re-planned)");
    v("stall_time_s", stall_time_s,
      "s; a confirmed path without progress this long has stalled (scan if near the target, else re-plan)");
    v("stall_distance", stall_distance, "m; moving less than this counts as no progress");
    v("max_home_attempts", max_home_attempts, "plans home tried before FAILED");
    v("start_escape_radius", start_escape_radius,
      "m; when the robot is too close to an obstacle, plans start from the nearest valid cell this near");
    v("home_dwell_s", home_dwell_s, "s the robot must stay still within home_tolerance of home before COMPLETED");
    v("home_still_distance", home_still_distance, "m; the pose moving less than this during the dwell counts as still");
    v("home_still_heading_deg", home_still_heading_deg, "deg; the heading turning less than this counts as still");
  }
};

enum class ExplorationState : int8_t {
  kInitializing = 0,
  kExploringMap = 1,
  kReturningHome = 2,
  kCompleted = 3,
  kFailed = 4,
};
enum class ExplorationStatusCode : int8_t { kInProgress = 0, kComplete = 1, kFailed = 2 };
const char* to_string(ExplorationState state);

struct ExplorationInput {
  int64_t now_us = 0;
  const OccupancyGrid* map = nullptr;   // a map received since the last update, else nullptr
  std::optional<Pose2D> pose;           // the latest pose, if a new one arrived
  std::vector<int64_t> confirmations;   // creation_time of each CONTROLLER_PATH confirmation received
};

struct ExplorationPath {
  int64_t utime = 0;  // creation time: the controller confirms with this
  std::vector<Pose2D> poses;
};

struct ExplorationStatusUpdate {
  int64_t utime = 0;
  ExplorationState state = ExplorationState::kInitializing;
  ExplorationStatusCode status = ExplorationStatusCode::kInProgress;
};

struct ExplorationOutput {
  std::optional<ExplorationPath> path;  // publish on CONTROLLER_PATH (new or re-sent)
  std::vector<ExplorationStatusUpdate> statuses;
  std::vector<std::string> log;          // what happened, for the process to print
};

class ExplorationStateMachine {
 public:
  ExplorationStateMachine(ExplorationParams params = {}, SearchParams search = {});

  ExplorationOutput update(const ExplorationInput& input);
  /// No exploring: once a map and a pose are in, RETURNING_HOME to `home` (the maze explorer's
  /// drive home after the robot was moved and SLAM relocalized). Call before the first update.
  void return_home_to(const Pose2D& home);

  ExplorationState state() const { return state_; }
  bool finished() const { return state_ == ExplorationState::kCompleted || state_ == ExplorationState::kFailed; }
  const std::string& failure_reason() const { return failure_reason_; }
  std::optional<Pose2D> home() const { return home_; }
  /// The path being followed (empty if none).
  const ExplorationPath& current_path() const { return path_; }
  bool path_confirmed() const { return confirmed_; }
  int targets_visited() const { return static_cast<int>(visited_.size()); }
  int64_t dropped_poses() const { return dropped_poses_; }
  const std::vector<Frontier>& last_frontiers() const { return frontiers_; }
  /// How long the pose has been still (within home_still_distance / _heading_deg), s.
  double still_for_s(int64_t now) const;

 private:
  enum class Phase { kSelect, kDriving, kScanning };

  void enter(ExplorationState next, ExplorationOutput& out, int64_t now);
  void fail(const std::string& reason, ExplorationOutput& out, int64_t now);
  void step_exploring(ExplorationOutput& out, int64_t now, bool map_changed);
  void step_returning(ExplorationOutput& out, int64_t now, bool map_changed);
  void select_target(ExplorationOutput& out, int64_t now);
  bool plan_and_send(const Pose2D& goal, ExplorationOutput& out, int64_t now, std::string* reason);
  bool remaining_path_valid() const;
  bool stalled(int64_t now);
  bool map_has_free_space_near(const Pose2D& p) const;
  void emit(ExplorationOutput& out, int64_t now, ExplorationStatusCode code);

  ExplorationParams params_;
  AStarPlanner planner_;
  OccupancyGrid map_;
  bool have_map_ = false;
  std::optional<Pose2D> pose_;
  std::optional<Pose2D> home_;
  bool return_home_only_ = false;
  ExplorationState state_ = ExplorationState::kInitializing;
  Phase phase_ = Phase::kSelect;
  Pose2D target_;
  ExplorationPath path_;
  bool path_active_ = false;
  bool confirmed_ = false;
  int64_t last_send_us_ = 0;
  int64_t drive_start_us_ = 0;
  Pose2D progress_pose_;        // where the robot was at progress_us_
  int64_t progress_us_ = 0;
  int64_t scan_until_us_ = 0;
  int64_t last_status_us_ = 0;
  bool status_sent_ = false;
  int home_attempts_ = 0;
  int64_t dropped_poses_ = 0;
  std::optional<Pose2D> still_pose_;  // where the robot has been still since still_since_us_
  int64_t still_since_us_ = 0;
  bool dwell_logged_ = false;
  std::vector<Point2> visited_;  // targets scanned (or given up)
  std::vector<Frontier> frontiers_;
  std::string failure_reason_;
};

}  // namespace botlab::planning
