#pragma once
// The report's Figs. 2 and 3 from a drive-square log: the pose trace of the loops and the speed
// over time, and the figures that summarise them (how far apart the loops run, how steady the
// speed is on the straight parts of the sides).
#include <cstdint>
#include <string>
#include <vector>

#include "common/pose2d.hpp"

namespace botlab::sim {

struct TimedValue {
  int64_t utime = 0;
  double value = 0.0;
};

struct SquareTraces {
  std::vector<StampedPose> truth;     // TRUE_POSE
  std::vector<StampedPose> odometry;  // MBOT_ODOMETRY
  std::vector<TimedValue> speed;      // MBOT_VEL vx (the firmware's measured body speed)
  std::vector<TimedValue> command;    // MBOT_VEL_CMD vx
  int64_t undecodable = 0;            // messages on these channels that failed to decode (skipped)
  bool truncated = false;             // the log ended mid-event (the tail was dropped)
};

/// Reads the traces of a log. Throws LogError if the file cannot be read.
SquareTraces read_square_traces(const std::string& log_path);

struct SquareFigures {
  int loops = 0;                         // complete loops found in the true trace
  double max_loop_distance_true = 0.0;   // m, largest distance from a point of one loop to another loop (TRUE_POSE)
  double max_loop_distance_true_steady = 0.0;  // the same without the start/stop corner (0.3 m around it)
  double max_loop_distance_odometry = 0.0;     // the same on MBOT_ODOMETRY (what the controller followed)
  // MBOT_VEL vx on the straight parts (farther than 0.3 m from every corner), and the true speed there.
  int straight_samples = 0;
  double speed_mean = 0.0, speed_std = 0.0, speed_min = 0.0, speed_max = 0.0;
  double true_speed_mean = 0.0, true_speed_std = 0.0, true_speed_min = 0.0, true_speed_max = 0.0;
};

/// The square starts at `start` (odometry frame = world frame at the start), side `side`,
/// counter-clockwise, as motion::square_path drives it.
SquareFigures analyse_square(const SquareTraces& traces, const Pose2D& start, double side);

/// Fig. 2 (XY trace, each true loop in its colour, odometry in purple) and Fig. 3 (speed over
/// time: measured MBOT_VEL, true speed, command). Throws std::runtime_error on write errors.
void plot_square_figures(const SquareTraces& traces, const Pose2D& start, double side, const std::string& fig2_png,
                         const std::string& fig3_png);

}  // namespace botlab::sim
