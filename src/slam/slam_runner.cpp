#include "slam/slam_runner.hpp"

#include <algorithm>

#include "common/conversions.hpp"
#include "common/time.hpp"

namespace botlab::slam {

namespace {
// Scans waiting for odometry; beyond this many the oldest is processed anyway.
constexpr size_t kMaxPending = 8;
}  // namespace

SlamRunner::SlamRunner(const SlamParams& params, Mode mode)
    : params_(params), slam_(std::make_unique<SlamSystem>(params, mode)) {}

void SlamRunner::rebuild(Mode mode) {
  slam_ = std::make_unique<SlamSystem>(params_, mode);
  pending_.clear();
}

SlamRunner::ResetResult SlamRunner::reset(Mode next, bool retain_pose, const OccupancyGrid* new_map,
                                          const OccupancyGrid* fallback_map, bool relocalize) {
  ResetResult r;
  if (next == Mode::kInvalid) {
    r.refusal = "unknown mode";
    return r;
  }
  const OccupancyGrid& current = slam_->map();
  const bool have_map =
      !current.empty() && std::any_of(current.cells().begin(), current.cells().end(), [](int8_t c) { return c != 0; });
  if (next == Mode::kLocalizationOnly && new_map == nullptr && !have_map && fallback_map == nullptr) {
    r.refusal = "localization_only needs a map (none given, none built)";
    return r;
  }
  if (new_map != nullptr) {  // a new map: start over on it
    if (retain_pose) {
      slam_->reset(next, true);
    } else {
      rebuild(next);
    }
    slam_->set_map(*new_map);
  } else if (retain_pose || next == Mode::kLocalizationOnly) {
    if (next == Mode::kLocalizationOnly && !have_map) slam_->set_map(*fallback_map);
    slam_->reset(next, retain_pose);  // keeps the map the mode uses
  } else {
    rebuild(next);  // a new map
  }
  r.accepted = true;
  r.relocalizing = relocalize && !retain_pose &&
                   (next == Mode::kLocalizationOnly || (next == Mode::kFullSlam && new_map != nullptr));
  if (r.relocalizing) slam_->request_relocalization();
  return r;
}

void SlamRunner::on_odometry(const mbot_lcm_msgs::pose2D_t& msg, int64_t arrival_utime) {
  slam_->add_odometry(stamped(msg), arrival_utime);
  drain(kMaxPending);
}

void SlamRunner::on_external_pose(const mbot_lcm_msgs::pose2D_t& msg, int64_t arrival_utime) {
  slam_->add_external_pose(stamped(msg), arrival_utime);
  drain(kMaxPending);
}

void SlamRunner::on_lidar(const mbot_lcm_msgs::lidar_t& msg, int64_t arrival_utime) {
  LaserScan scan = scan_from_lcm(msg, &bad_times_);
  if (slam_->admit_scan(scan, arrival_utime)) pending_.push_back(std::move(scan));
  // A live robot must not stall when odometry stops: process old scans anyway.
  drain(kMaxPending);
}

void SlamRunner::flush() { drain(0); }

void SlamRunner::drain(size_t keep) {
  while (!pending_.empty()) {
    const bool ready = slam_->ready(pending_.front());
    if (!ready && pending_.size() <= keep) break;
    if (!ready) ++scans_forced;
    const LaserScan scan = std::move(pending_.front());
    pending_.pop_front();
    Stopwatch watch;
    const bool updated = slam_->process_scan(scan);
    if (!updated) continue;
    update_seconds_.push_back(watch.elapsed_seconds());
    trajectory_.push_back(slam_->pose());
    if (snapshot_every > 0 && static_cast<int64_t>(trajectory_.size()) % snapshot_every == 1) {
      snapshots_.push_back({slam_->pose().utime, slam_->particles()});
    }
    if (on_update) on_update(*slam_);
  }
}

}  // namespace botlab::slam
