#pragma once
// Scoring pieces of the competition tasks, without I/O, all judged from the ground truth
// (TRUE_POSE), never from SLAM.
// - circuit_loops: how many times, and how fast, a trajectory drove a closed waypoint circuit.
//   The waypoints (the circuit without its first point, which equals its last) must be passed in
//   order, each within `radius`; a loop ends at its last waypoint. The clock starts when the robot
//   first moves (farther than start_motion from its first pose).
// - home_error: distance and heading difference of a pose to home.
#include <cstdint>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"

namespace botlab::competition {

struct CircuitResult {
  int loops_done = 0;
  int waypoints_passed = 0;         // in total, over all loops
  double start_s = -1.0;            // when the robot first moved (trajectory time, s)
  std::vector<double> loop_times_s;  // duration of each finished loop
  double duration_s = -1.0;         // start -> end of the last finished loop (-1: none finished)
  Point2 next_waypoint;             // the waypoint not (yet) passed when the trajectory ended
};

CircuitResult circuit_loops(const std::vector<Point2>& circuit, int loops, const std::vector<StampedPose>& trajectory,
                            double radius = 0.15, double start_motion = 0.02);

struct HomeError {
  double distance_m = 0.0;
  double heading_deg = 0.0;  // |angle difference|
};
HomeError home_error(const Pose2D& pose, const Pose2D& home);

}  // namespace botlab::competition
