#include "slam/slam_node.hpp"

#include <cmath>
#include <fmt/format.h>

#include "common/conversions.hpp"
#include "common/map_file.hpp"

namespace botlab::slam {

Mode mode_from_code(int code) {
  switch (code) {
    case 0: return Mode::kMappingOnly;
    case 1: return Mode::kActionOnly;
    case 2: return Mode::kLocalizationOnly;
    case 3: return Mode::kFullSlam;
    case 99: return Mode::kIdle;
    default: return Mode::kInvalid;
  }
}

mbot_lcm_msgs::particles_t particles_message(const SlamSystem& slam) {
  mbot_lcm_msgs::particles_t msg;
  msg.utime = slam.pose().utime;
  const auto& ps = slam.particles();
  msg.num_particles = static_cast<int32_t>(ps.size());
  msg.particles.resize(ps.size());
  for (size_t i = 0; i < ps.size(); ++i) {
    msg.particles[i].pose = to_lcm(ps[i].pose, msg.utime);
    msg.particles[i].parent_pose = to_lcm(ps[i].parent, msg.utime);
    msg.particles[i].weight = ps[i].weight;
  }
  return msg;
}

SlamNode::SlamNode(const SlamParams& params, Mode mode, SlamNodeOptions options, std::optional<OccupancyGrid> map)
    : runner_(params, mode),
      options_(std::move(options)),
      map_(std::move(map)),
      map_period_us_(static_cast<int64_t>(params.map_publish_period * 1e6)) {
  runner_.on_update = [this](const SlamSystem& s) {
    // Mapping-only takes its poses from SLAM_POSE: publishing them again would feed them back.
    if (s.mode() != Mode::kMappingOnly) {
      out_.poses.push_back(to_lcm(s.pose().pose, s.pose().utime));
      out_.particles.push_back(particles_message(s));
    }
    if (!recorded_ && s.relocalization().converged) {
      recorded_ = true;
      const RelocalizationResult& r = s.relocalization();
      out_.relocalized = r;
      out_.log.push_back(fmt::format("relocalized at ({:.3f}, {:.3f}, {:.1f} deg) after {} updates, {:.1f} s", r.pose.x,
                                     r.pose.y, r.pose.theta * 180.0 / M_PI, r.updates,
                                     static_cast<double>(r.utime - r.started) * 1e-6));
      if (options_.continue_in_slam) runner_.slam().reset(Mode::kFullSlam, true);
    }
  };
}

void SlamNode::on_odometry(const mbot_lcm_msgs::pose2D_t& msg, int64_t now) { runner_.on_odometry(msg, now); }

void SlamNode::on_lidar(const mbot_lcm_msgs::lidar_t& msg, int64_t now) { runner_.on_lidar(msg, now); }

void SlamNode::on_mapping_pose(const mbot_lcm_msgs::pose2D_t& msg, int64_t now) {
  if (runner_.slam().mode() == Mode::kMappingOnly) runner_.on_external_pose(msg, now);
}

void SlamNode::on_reset(const mbot_lcm_msgs::mbot_slam_reset_t& msg, const OccupancyGrid* new_map,
                        const std::string& map_error) {
  const Mode next = mode_from_code(msg.slam_mode);
  if (next == Mode::kInvalid) {
    ++resets_rejected_;
    out_.log.push_back(fmt::format("MBOT_SYSTEM_RESET with unknown slam_mode {} ignored", msg.slam_mode));
    return;
  }
  if (!map_error.empty()) {
    ++resets_rejected_;
    out_.log.push_back("reset refused: " + map_error);
    return;
  }
  const SlamRunner::ResetResult r =
      runner_.reset(next, msg.retain_pose != 0, new_map, map_ ? &*map_ : nullptr, options_.relocalize_on_reset);
  if (!r.accepted) {
    ++resets_rejected_;
    out_.log.push_back(fmt::format("reset to {} refused: {}", mode_name(next), r.refusal));
    return;
  }
  if (new_map != nullptr) {
    map_ = *new_map;
    options_.map_path = msg.slam_map_location;
  }
  if (r.relocalizing) recorded_ = false;
  out_.log.push_back(fmt::format("mode {}{}", mode_name(next), r.relocalizing ? ", relocalizing" : ""));
  last_status_ = 0;  // SLAM_STATUS at once
}

void SlamNode::tick(int64_t now) {
  const SlamSystem& s = runner_.slam();
  const SlamCounters& c = s.counters();
  // A line for the user every report period: what SLAM is doing and how well.
  if (last_report_ < 0) last_report_ = now;
  const auto report_period = static_cast<int64_t>(options_.report_period_s * 1e6);
  if (now - last_report_ >= report_period) {
    const double secs = static_cast<double>(now - last_report_) * 1e-6;
    out_.log.push_back(fmt::format(
        "{} | {:.1f} scans/s in, {:.1f} updates/s | {} particles | quality {:.2f} | pose ({:.3f}, {:.3f}, {:.3f}) | "
        "dropped: {} no pose, {} clock",
        mode_name(s.mode()), static_cast<double>(c.scans - scans_at_report_) / secs,
        static_cast<double>(c.updates - updates_at_report_) / secs, s.particles().size(), s.last_quality(),
        s.pose().pose.x, s.pose().pose.y, s.pose().pose.theta, c.skipped_no_pose, c.clock_rejected));
    last_report_ = now;
    updates_at_report_ = c.updates;
    scans_at_report_ = c.scans;
  }
  if (now - last_status_ >= static_cast<int64_t>(options_.status_period_s * 1e6)) {
    last_status_ = now;
    mbot_lcm_msgs::slam_status_t st;
    st.utime = now;
    st.slam_mode = static_cast<int32_t>(s.mode());
    st.map_path = options_.map_path;
    // slam_status_t has no counter fields: once stamps were rejected as clock jumps (or a new
    // time base reset the buffers), map_path carries a note after the path.
    if (c.clock_rejected > 0 || c.clock_resets > 0) {
      st.map_path += " [clock_rejected=" + std::to_string(c.clock_rejected) +
                     " clock_resets=" + std::to_string(c.clock_resets) + "]";
    }
    out_.status = st;
  }
  if (options_.checkpoints && now - last_checkpoint_ >= static_cast<int64_t>(options_.checkpoint_period_s * 1e6) &&
      s.started() && (s.mode() == Mode::kFullSlam || s.mode() == Mode::kLocalizationOnly)) {
    last_checkpoint_ = now;
    out_.checkpoint_due = true;
  }
  if (now - last_map_ >= map_period_us_ && s.mode() != Mode::kIdle) {
    last_map_ = now;
    out_.map = to_lcm(s.map(), now);
  }
}

SlamNodeOutput SlamNode::take_output() {
  SlamNodeOutput o = std::move(out_);
  out_ = SlamNodeOutput{};
  return o;
}

}  // namespace botlab::slam
