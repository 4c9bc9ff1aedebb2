#include "slam/sensor_model.hpp"

#include <algorithm>
#include <cmath>

namespace botlab::slam {

SensorModel::SensorModel(const SensorModelParams& params, const MappingParams& mapping, const Pose2D& lidar_in_robot)
    : params_(params),
      meters_per_cell_(mapping.meters_per_cell),
      origin_x_(mapping.origin_x),
      origin_y_(mapping.origin_y),
      min_distance_(mapping.min_laser_distance),
      max_distance_(mapping.max_laser_distance),
      lidar_(lidar_in_robot) {}

double SensorModel::ray_log_likelihood(int32_t squared_cells) const {
  const double far = params_.far_distance > 0.0 ? params_.far_distance : (params_.search_range + 1) * meters_per_cell_;
  const double d2 = squared_cells == kFar ? far * far : double(squared_cells) * meters_per_cell_ * meters_per_cell_;
  return -d2 / (2.0 * params_.sigma_hit * params_.sigma_hit);
}

void SensorModel::rebuild_lut() {
  const int far_code = field_.far_code();
  lut_.assign(static_cast<size_t>(far_code) + 1, 0.0);
  for (int c = 0; c < far_code; ++c) lut_[static_cast<size_t>(c)] = ray_log_likelihood(c);
  lut_[static_cast<size_t>(far_code)] = ray_log_likelihood(kFar);
  scaled_for_ = -1.0;
}

void SensorModel::set_map(const OccupancyGrid& grid) {
  meters_per_cell_ = grid.meters_per_cell();
  origin_x_ = grid.origin_x();
  origin_y_ = grid.origin_y();
  field_.compute(grid, params_.occupied_threshold, params_.search_range);
  rebuild_lut();
}

void SensorModel::update_map(const OccupancyGrid& grid, const CellBox& changed) {
  if (!has_map() || grid.width() != field_.width() || grid.height() != field_.height() ||
      grid.meters_per_cell() != meters_per_cell_) {
    set_map(grid);
    return;
  }
  field_.update(grid, changed);
}

void SensorModel::prepare_scan(const LaserScan& scan, const StampedPose& prev, const StampedPose& cur) {
  ex_.clear();
  ey_.clear();
  const size_t n = std::min(scan.ranges.size(), scan.thetas.size());
  const bool timed = scan.times.size() == n;
  const size_t stride = static_cast<size_t>(std::max(1, params_.ray_stride));
  const double inv_cell = 1.0 / meters_per_cell_;
  const Pose2D cur_inv = inverse(cur.pose);
  for (size_t i = 0; i < n; i += stride) {
    if (classify_range(scan.ranges[i], min_distance_, max_distance_) != RayClass::kValid) continue;
    if (!std::isfinite(scan.thetas[i])) continue;
    const Pose2D robot = timed ? compose(cur_inv, pose_at(prev, cur, scan.times[i])) : Pose2D{};
    const Pose2D sensor = compose(robot, lidar_);
    const double heading = sensor.theta + static_cast<double>(scan.thetas[i]);
    const double r = scan.ranges[i];
    ex_.push_back((sensor.x + r * std::cos(heading)) * inv_cell);
    ey_.push_back((sensor.y + r * std::sin(heading)) * inv_cell);
  }
}

void SensorModel::ray_ends(std::vector<Point2>& out) const {
  out.resize(ex_.size());
  for (size_t i = 0; i < ex_.size(); ++i) out[i] = {ex_[i] * meters_per_cell_, ey_[i] * meters_per_cell_};
}

template <class Lut>
double SensorModel::sum_over_rays(const Pose2D& pose, const Lut& lut) const {
  const int w = field_.width(), h = field_.height();
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double gx = (pose.x - origin_x_) / meters_per_cell_, gy = (pose.y - origin_y_) / meters_per_cell_;
  const uint16_t* d2 = field_.data();
  const double far_value = lut[static_cast<size_t>(field_.far_code())];
  const double wd = w, hd = h;
  double sum = 0.0;
  const size_t n = ex_.size();
  const double* ex = ex_.data();
  const double* ey = ey_.data();
  for (size_t i = 0; i < n; ++i) {
    const double u = gx + c * ex[i] - s * ey[i];
    const double v = gy + s * ex[i] + c * ey[i];
    if (u >= 0.0 && v >= 0.0 && u < wd && v < hd) {
      const size_t idx = static_cast<size_t>(static_cast<int>(v)) * static_cast<size_t>(w) + static_cast<size_t>(static_cast<int>(u));
      sum += lut[d2[idx]];
    } else {
      sum += far_value;
    }
  }
  return sum;
}

double SensorModel::log_likelihood(const Pose2D& pose) const {
  if (!has_map()) return 0.0;
  return params_.likelihood_scale * sum_over_rays(pose, lut_);
}

double SensorModel::log_likelihood(const Pose2D& pose, double sigma_scale) const {
  if (!has_map()) return 0.0;
  if (sigma_scale == 1.0) return log_likelihood(pose);
  if (scaled_for_ != sigma_scale) {
    scaled_lut_ = lut_;
    const double f = 1.0 / (sigma_scale * sigma_scale);
    for (double& x : scaled_lut_) x *= f;
    scaled_for_ = sigma_scale;
  }
  return params_.likelihood_scale * sum_over_rays(pose, scaled_lut_);
}

double SensorModel::fit_fraction(const Pose2D& pose, double hit_distance) const {
  if (!has_map() || ex_.empty()) return 0.0;
  const double cells = hit_distance / meters_per_cell_;
  const int32_t limit = static_cast<int32_t>(std::floor(cells * cells));
  std::vector<double> fit(lut_.size(), 0.0);
  for (size_t c = 0; c + 1 < fit.size(); ++c) fit[c] = static_cast<int32_t>(c) <= limit ? 1.0 : 0.0;
  return sum_over_rays(pose, fit) / static_cast<double>(ex_.size());
}

}  // namespace botlab::slam
