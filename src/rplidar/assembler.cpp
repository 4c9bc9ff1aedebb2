#include "rplidar/assembler.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace botlab::rplidar {

void validate(const RplidarParams& p) {
  if (p.keep_every < 1) throw std::invalid_argument("rplidar.keep_every must be >= 1");
  if (p.order != "time" && p.order != "theta") throw std::invalid_argument("rplidar.order must be 'time' or 'theta'");
  if (p.min_nodes < 1 || p.max_nodes < p.min_nodes) {
    throw std::invalid_argument("rplidar.min_nodes must be >= 1 and <= rplidar.max_nodes");
  }
  if (!(p.response_timeout_s > 0.0) || !(p.no_data_timeout_s > 0.0) || !(p.reconnect_interval_s > 0.0) ||
      !(p.reset_wait_s >= 0.0)) {
    throw std::invalid_argument("rplidar timeouts must be positive");
  }
}

RevolutionAssembler::RevolutionAssembler(const RplidarParams& params) : params_(params) {
  validate(params_);
  by_theta_ = params_.order == "theta";
  nodes_.reserve(static_cast<std::size_t>(params_.max_nodes) + 1);
}

void RevolutionAssembler::reset() {
  if (!nodes_.empty()) ++stats_.dropped_partial;
  nodes_.clear();
  started_ = false;
}

std::optional<mbot_lcm_msgs::lidar_t> RevolutionAssembler::add(const RawNode& node, int64_t utime) {
  std::optional<mbot_lcm_msgs::lidar_t> out;
  if (node.start) {
    if (!started_) {
      if (!nodes_.empty()) ++stats_.dropped_partial;
    } else if (static_cast<int>(nodes_.size()) < params_.min_nodes) {
      ++stats_.dropped_short;
    } else if (static_cast<int>(nodes_.size()) > params_.max_nodes) {
      ++stats_.dropped_long;
    } else {
      out = build(utime);
      ++stats_.revolutions;
    }
    nodes_.clear();
    started_ = true;
    start_utime_ = utime;
  }
  if (static_cast<int>(nodes_.size()) <= params_.max_nodes) nodes_.push_back(node);  // one past max marks "too long"
  return out;
}

mbot_lcm_msgs::lidar_t RevolutionAssembler::build(int64_t end_utime) const {
  mbot_lcm_msgs::lidar_t msg{};
  const std::size_t n = nodes_.size();
  const double span = static_cast<double>(std::max<int64_t>(0, end_utime - start_utime_));
  const auto keep = static_cast<std::size_t>(params_.keep_every);
  for (std::size_t i = 0; i < n; i += keep) {
    const RawNode& node = nodes_[i];
    const bool hit = node.distance_q2 != 0 && node.quality != 0;
    msg.ranges.push_back(hit ? static_cast<float>(node.distance_m()) : 0.0f);
    msg.thetas.push_back(static_cast<float>(ccw_theta(node.angle_q6, params_.angle_offset)));
    msg.times.push_back(start_utime_ + static_cast<int64_t>(span * static_cast<double>(i) / static_cast<double>(n)));
    msg.intensities.push_back(static_cast<float>(node.quality));
  }
  if (by_theta_) {
    std::vector<std::size_t> idx(msg.ranges.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return msg.thetas[a] < msg.thetas[b]; });
    mbot_lcm_msgs::lidar_t sorted{};
    for (std::size_t k : idx) {
      sorted.ranges.push_back(msg.ranges[k]);
      sorted.thetas.push_back(msg.thetas[k]);
      sorted.times.push_back(msg.times[k]);
      sorted.intensities.push_back(msg.intensities[k]);
    }
    msg = std::move(sorted);
  }
  msg.num_ranges = static_cast<int32_t>(msg.ranges.size());
  msg.utime = msg.times.empty() ? end_utime : *std::max_element(msg.times.begin(), msg.times.end());
  return msg;
}

}  // namespace botlab::rplidar
