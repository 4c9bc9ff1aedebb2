#pragma once
// Reading CARMEN laser logs (text: FLASER and ODOM lines; SOURCES.md) and the Intel JSON subset
// ({"map": {timestamp: {x, y, theta, range[]}}}), and converting them to botlab's LCM messages.
// Malformed lines are skipped and counted by reason, never fatal.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/pose2d.hpp"

namespace botlab::logtools {

struct CarmenScan {
  int64_t utime = 0;           // from the ipc timestamp (s -> µs)
  std::vector<float> ranges;   // beams evenly over 180°, from -90° counter-clockwise
  Pose2D pose;                 // the line's pose fields (corrected logs: the corrected pose)
  Pose2D odometry;             // the line's odometry fields
  std::string signature;       // the ranges in mm, to match scans across logs
};

struct CarmenOdom {
  int64_t utime = 0;
  Pose2D pose;
};

struct CarmenLog {
  std::vector<CarmenScan> scans;
  std::vector<CarmenOdom> odometry;  // ODOM lines
  int64_t lines = 0;
  int64_t comments = 0;
  int64_t other_messages = 0;  // valid lines of other message types (PARAM, NEFF, ...), ignored
  std::map<std::string, int64_t> malformed;  // reason -> count
  int64_t malformed_total() const;
};

/// Parses CARMEN text.
CarmenLog parse_carmen(const std::string& text);
/// Parses the Intel JSON subset. A document that is not JSON or lacks "map" throws
/// std::runtime_error; malformed entries are skipped and counted.
CarmenLog parse_intel_json(const std::string& text);
/// Reads a file by its name: *.gz through gzip -dc first, then *.json (or *.json.gz) as JSON, anything
/// else as CARMEN text.
/// Throws std::runtime_error if it cannot be read.
CarmenLog read_carmen_file(const std::string& path);

/// Beam angles (rad, counter-clockwise, ascending) for an n-beam 180° scan starting at -90°:
/// odd n (181, 361) spans -90°..+90° inclusive, even n (180) steps 180°/n.
std::vector<float> beam_angles(size_t n);

struct ConversionStats {
  int64_t lidar = 0, odometry = 0, truth = 0;
  int64_t truth_unmatched = 0;  // scans without a corrected pose
};

/// Writes LIDAR, MBOT_ODOMETRY (from the scans' odometry fields, and the ODOM lines if
/// use_odom_lines) and TRUE_POSE (from `truth`, matched by timestamp within 1 ms, else by identical
/// ranges) to an LCM log.
ConversionStats write_lcm_log(const CarmenLog& log, const CarmenLog* truth, const std::string& path, bool use_odom_lines);

}  // namespace botlab::logtools
