#include "slam_runner.hpp"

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
