#pragma once
// Accuracy measures for SLAM (no I/O beyond parsing text given to it):
// - pose error of an estimated trajectory against a reference at matching times (the reference
//   interpolated at each estimate time): RMS, mean and max of translation and rotation;
// - Kümmerle et al. 2009 relation error: for each relation (t1, t2, reference relative pose),
//   the estimate's relative pose between t1 and t2 compared with the reference;
// - map quality against a ground-truth map: occupied-cell precision and recall with a one-cell
//   tolerance, and free-space agreement.
#include <cstdint>
#include <string>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"

namespace botlab::slam {

struct ErrorStats {
  int count = 0;
  double rms = 0.0, mean = 0.0, max = 0.0, stddev = 0.0;
};
ErrorStats error_stats(const std::vector<double>& errors);

struct PoseErrorReport {
  ErrorStats translation;  // m
  ErrorStats rotation;     // rad
  std::vector<double> times;  // s, of the matched estimate samples
  std::vector<double> translation_errors, rotation_errors;
  int unmatched = 0;  // estimate samples outside the reference's time span (or in a gap)
};

/// Aligns nothing: both trajectories must be in the same frame (see align_first_pose).
/// Reference samples farther than max_gap_us apart are not interpolated across.
PoseErrorReport pose_error(const std::vector<StampedPose>& estimate, const std::vector<StampedPose>& reference,
                           int64_t max_gap_us = 200'000);

/// Moves `trajectory` rigidly so that its pose at the first reference-matched time equals the
/// reference's pose there.
std::vector<StampedPose> align_first_pose(const std::vector<StampedPose>& trajectory,
                                          const std::vector<StampedPose>& reference, int64_t max_gap_us = 200'000);

/// Moves `trajectory` rigidly (rotation + translation, no scale) to minimise the sum of squared
/// position differences to the reference at the matched times (Horn/Umeyama in 2-D).
std::vector<StampedPose> align_least_squares(const std::vector<StampedPose>& trajectory,
                                             const std::vector<StampedPose>& reference, int64_t max_gap_us = 200'000);

struct Relation {
  double t1 = 0.0, t2 = 0.0;  // s
  Pose2D delta;               // reference pose of t2 in the frame of t1
};
/// Parses "t1 t2 x y z roll pitch yaw" lines; malformed lines are skipped and counted.
std::vector<Relation> parse_relations(const std::string& text, int* malformed = nullptr);

struct RelationErrorReport {
  ErrorStats translation;  // m, |translation of (estimate delta ⊖ reference delta)|
  ErrorStats rotation;     // rad
  int used = 0, skipped = 0;  // skipped: an end has no estimate within tolerance
};
/// Estimate poses are looked up at t1 and t2 (nearest sample within tolerance_s).
RelationErrorReport relation_error(const std::vector<StampedPose>& estimate, const std::vector<Relation>& relations,
                                   double tolerance_s = 1e-5);

struct MapQuality {
  double precision = 0.0;  // estimated occupied cells with a true obstacle within one cell
  double recall = 0.0;     // observable true obstacle cells with an estimated one within one cell
  double free_agreement = 0.0;  // true free cells the estimate observed that it calls free
  int64_t estimated_occupied = 0, true_observable = 0, compared_free = 0;
};
/// Both maps are compared in world coordinates (the estimate's cells are looked up in the truth
/// by their centres). A true obstacle cell is "observable" when it borders true free space and
/// the estimate has observed (non-zero log-odds) some cell within one cell of it.
MapQuality map_quality(const OccupancyGrid& estimate, const OccupancyGrid& truth, int occupied_threshold = 0);

/// TUM trajectory text: "t x y z qx qy qz qw" per line, t in seconds.
std::string to_tum(const std::vector<StampedPose>& trajectory);
std::vector<StampedPose> parse_tum(const std::string& text, int* malformed = nullptr);

}  // namespace botlab::slam
