#pragma once
// Likelihood-field sensor model (report eqs. 30-31), in log space: each used ray contributes
//   log p = -d^2 / (2 sigma_hit^2)          (the constant factor of eq. 30 cancels in normalisation)
// where d is the distance from the ray's end cell to the nearest obstacle (log-odds above
// `occupied_threshold`) within `search_range` cells, or `far_distance` when there is none; the
// scan's log-likelihood is the sum over rays (eq. 31 as a sum of logs, so hundreds of rays do not
// underflow), times likelihood_scale. The nearest-obstacle distances come from an
// ObstacleDistanceField, equal to the report's BFS (tests/slam check both agree).
//
// Hot loop: prepare_scan() turns each used ray into its end point in the robot frame at the
// scan's reference time (moving-scan corrected: the robot pose at the ray's time interpolated
// between the previous and the current pose, expressed relative to the current one); scoring a
// particle is then a rotation, a translation and one table lookup per ray, with no allocation.
#include <cstdint>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "slam/laser_scan.hpp"
#include "slam/mapping.hpp"
#include "slam/obstacle_distance.hpp"
#include "slam/slam_params.hpp"

namespace botlab::slam {

class SensorModel {
 public:
  SensorModel(const SensorModelParams& params, const MappingParams& mapping, const Pose2D& lidar_in_robot = {});

  /// Recomputes the distance field for a new map.
  void set_map(const OccupancyGrid& grid);
  /// Updates the distance field after the map changed inside `changed` only.
  void update_map(const OccupancyGrid& grid, const CellBox& changed);
  bool has_map() const { return field_.width() > 0; }

  /// Precomputes the rays of a scan. `prev` and `cur` are the robot poses (any common frame,
  /// e.g. odometry) at the previous and current scan reference times.
  void prepare_scan(const LaserScan& scan, const StampedPose& prev, const StampedPose& cur);
  int num_rays() const { return static_cast<int>(ex_.size()); }
  /// The prepared rays' end points in the robot frame (m), for the scan matcher.
  void ray_ends(std::vector<Point2>& out) const;
  double origin_x() const { return origin_x_; }
  double origin_y() const { return origin_y_; }
  double meters_per_cell() const { return meters_per_cell_; }

  /// Log-likelihood of the prepared scan from `pose` (eq. 31 in log space, times likelihood_scale).
  double log_likelihood(const Pose2D& pose) const;
  /// Same with sigma multiplied by `sigma_scale` (relocalization anneals it).
  double log_likelihood(const Pose2D& pose, double sigma_scale) const;
  /// Share of the prepared rays whose end lies within `hit_distance` m of an obstacle.
  double fit_fraction(const Pose2D& pose, double hit_distance) const;

  /// The per-ray log-likelihood for a squared cell distance (kFar for none): eq. 30 in logs.
  double ray_log_likelihood(int32_t squared_cells) const;
  const ObstacleDistanceField& field() const { return field_; }
  const SensorModelParams& params() const { return params_; }
  /// Changes the factor on the log-likelihood (full SLAM tempers it, localization does not).
  void set_likelihood_scale(double scale) { params_.likelihood_scale = scale; }

 private:
  template <class Lut>
  double sum_over_rays(const Pose2D& pose, const Lut& lut) const;
  void rebuild_lut();

  SensorModelParams params_;
  double meters_per_cell_ = 0.05;
  double origin_x_ = 0.0, origin_y_ = 0.0;
  double min_distance_ = 0.1, max_distance_ = 12.0;
  Pose2D lidar_;
  ObstacleDistanceField field_;
  std::vector<double> lut_;  // log-likelihood by field code (squared cells; far_code() last)
  mutable std::vector<double> scaled_lut_;
  mutable double scaled_for_ = -1.0;
  std::vector<double> ex_, ey_;  // ray ends, robot frame at the current time, in cells
};

}  // namespace botlab::slam
