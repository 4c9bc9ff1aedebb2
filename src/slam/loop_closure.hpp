#pragma once
// The scan graph, I/O-free: full SLAM's pose graph of scans with loop closure (params:
// PoseGraphParams). Each node keeps its scan twice, as points for matching and as the rays it
// mapped, both in the node's frame, so that a node that moves takes its scan along.
//   - A new node starts at the front end's relative motion from the previous node and is matched
//     against a submap of the points of the few nodes before it (the chain edge). Matching the
//     whole map instead would tie it to what the map already holds, the loop's error included.
//   - Every `loop_every` nodes its scan is matched against the submaps of older nodes nearby (at
//     least loop_min_path of travel behind); a good match is a loop closure.
//   - After a closure the graph is optimised (PoseGraph, Ceres). add_node() then says whether a
//     node moved by more than rerender_shift: the caller draws the map anew from rays_in_world()
//     and moves its particles by correction().
#include <cstdint>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"
#include "slam/laser_scan.hpp"
#include "slam/obstacle_distance.hpp"
#include "slam/pose_graph.hpp"
#include "slam/scan_matcher.hpp"
#include "slam/slam_params.hpp"

namespace botlab::slam {

struct ScanGraphCounters {
  int64_t nodes = 0;
  int64_t chain_matched = 0;    // chain edges from a good match
  int64_t chain_unmatched = 0;  // chain edges from the front end's motion (no good match)
  int64_t loop_searches = 0;
  int64_t loop_tries = 0;       // old nodes matched against
  int64_t loop_closures = 0;
  int64_t optimisations = 0;
  int64_t rerenders = 0;        // optimisations that moved a node by more than rerender_shift
  double chain_seconds = 0.0, loop_seconds = 0.0, optimise_seconds = 0.0;
};

class ScanGraph {
 public:
  /// `matcher` gives the matcher's likelihood settings (sigma, levels, refinement); the windows and
  /// scores are the graph's own. `meters_per_cell` and `search_range` (cells) shape the submaps.
  ScanGraph(const PoseGraphParams& params, const ScanMatcherConfig& matcher, double meters_per_cell, int search_range);

  /// A node at the front end's pose with the rays its scan mapped there (world frame; the hits are
  /// its points). Returns true when the graph was optimised and some node moved by more than
  /// rerender_shift.
  bool add_node(int64_t utime, const Pose2D& front_pose, const std::vector<AdjustedRay>& world_rays);
  /// More rays mapped (world frame) while the robot stood at the newest node; stored in its frame.
  /// Ignored before the first node.
  void add_rays(const std::vector<AdjustedRay>& world_rays);
  /// The newest node's rays in the world at its optimised pose.
  void rays_in_world(size_t node, std::vector<AdjustedRay>& out) const;
  /// Moves a front-end pose taken at the newest node's time into the optimised graph's frame.
  Pose2D correction(const Pose2D& front_pose) const;
  /// The front end now agrees with the graph (after the caller applied correction()).
  void front_end_corrected();

  size_t size() const { return graph_.nodes().size(); }
  /// Every node at its optimised pose, stamped with its scan's time.
  std::vector<StampedPose> trajectory() const;
  const PoseGraph& graph() const { return graph_; }
  const ScanGraphCounters& counters() const { return counters_; }
  void clear();

 private:
  struct Node {
    std::vector<Point2> points;     // robot frame
    std::vector<AdjustedRay> rays;  // node frame
    double path = 0.0;              // m travelled from the first node
    int64_t utime = 0;
  };
  /// Matches `points` from `initial` against the points of `members` at their graph poses.
  ScanMatchResult match_submap(const std::vector<size_t>& members, const std::vector<Point2>& points,
                               const Pose2D& initial, double window_xy, double window_theta);
  bool search_loops(size_t i);

  PoseGraphParams params_;
  ScanMatcherConfig matcher_config_;
  double res_;
  int search_range_;
  PoseGraph graph_;
  std::vector<Node> nodes_;
  Pose2D front_prev_;        // the front end's pose at the newest node
  std::vector<Point2> submap_points_;  // scratch: a submap's points in the world
  OccupancyGrid submap_;
  ObstacleDistanceField field_;
  ScanGraphCounters counters_;
};

}  // namespace botlab::slam
