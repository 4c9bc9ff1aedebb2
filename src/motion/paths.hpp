#pragma once
// Paths the drive programs send: a square and a waypoint circuit, as path2D_t.
#include <mbot_lcm_msgs/path2D_t.hpp>

#include <cstdint>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"

namespace botlab::motion {

/// `loops` times around a square of side `side` metres, counter-clockwise, starting and ending
/// at `start` (first leg along start's heading). path[0] = start; corner poses point along the
/// next leg; the final pose has start's heading.
std::vector<Pose2D> square_path(const Pose2D& start, double side, int loops);

/// Poses through the waypoints, each heading towards the next (the last keeps the previous
/// heading), with path[0] = `current` prepended.
std::vector<Pose2D> waypoint_path(const Pose2D& current, const std::vector<Point2>& waypoints);

mbot_lcm_msgs::path2D_t to_path_message(const std::vector<Pose2D>& poses, int64_t utime);

}  // namespace botlab::motion
