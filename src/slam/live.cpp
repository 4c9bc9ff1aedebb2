#include "slam/live.hpp"

#include <mbot_lcm_msgs/mbot_slam_reset_t.hpp>
#include <spdlog/spdlog.h>

#include <sstream>
#include <stdexcept>

#include "common/channels.hpp"
#include "common/grid_crop.hpp"
#include "common/lcm_bus.hpp"
#include "common/lcm_url.hpp"
#include "common/map_file.hpp"
#include "common/time.hpp"
#include "slam/checkpoint.hpp"
#include "slam/replay.hpp"
#include "slam/slam_node.hpp"

namespace botlab::slam {

Pose2D parse_pose(const std::string& text, const std::string& flag) {
  std::istringstream in(text);
  Pose2D p;
  char sep;
  const auto fail = [&] { return std::invalid_argument(flag + ": expected 'x,y,theta', got '" + text + "'"); };
  if (!(in >> p.x)) throw fail();
  if (in.peek() == ',') in >> sep;
  if (!(in >> p.y)) throw fail();
  if (in.peek() == ',') in >> sep;
  if (!(in >> p.theta)) throw fail();
  return p;
}

int run_live(const LiveOptions& o, const SlamParams& params, std::optional<OccupancyGrid> map,
             const std::atomic<bool>& stop) {
  LcmBus bus(resolve_lcm_url(o.lcm_url));
  SlamNodeOptions no;
  no.relocalize_on_reset = o.relocalize_on_reset;
  no.continue_in_slam = o.continue_in_slam;
  no.checkpoints = !o.state_dir.empty();
  no.checkpoint_period_s = o.checkpoint_period_s;
  no.map_path = o.map_file;
  const Mode mode = o.listen_for_mode ? Mode::kIdle : o.mode;
  SlamNode node(params, mode, no, map);
  SlamSystem& slam = node.runner().slam();
  if (map) slam.set_map(*map);
  if (o.initial_pose) slam.set_initial_pose(*o.initial_pose);
  if (o.random_initial_pos) slam.request_relocalization();
  // A checkpoint of an earlier run (killed): continue on its map, in its frame.
  if (!o.state_dir.empty() && (mode == Mode::kFullSlam || mode == Mode::kLocalizationOnly)) {
    try {
      if (auto ck = load_checkpoint(o.state_dir)) {
        if (mode == Mode::kFullSlam) node.runner().slam().set_map(ck->map);
        node.runner().slam().resume_from(ck->pose.pose, ck->odometry);
        spdlog::info("mbot_slam: resuming from {} at ({:.3f}, {:.3f}, {:.3f})", checkpoint_path(o.state_dir),
                     ck->pose.pose.x, ck->pose.pose.y, ck->pose.pose.theta);
      }
    } catch (const std::exception& e) {
      spdlog::warn("mbot_slam: ignoring the checkpoint: {}", e.what());
    }
  }
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kOdometry, [&](const mbot_lcm_msgs::pose2D_t& m) { node.on_odometry(m, now_utime()); });
  bus.subscribe<mbot_lcm_msgs::lidar_t>(channels::kLidar, [&](const mbot_lcm_msgs::lidar_t& m) { node.on_lidar(m, now_utime()); });
  const std::string pose_channel = o.pose_channel == "auto" ? channels::kSlamPose : o.pose_channel;
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(pose_channel, [&](const mbot_lcm_msgs::pose2D_t& m) { node.on_mapping_pose(m, now_utime()); });
  bus.subscribe<mbot_lcm_msgs::mbot_slam_reset_t>(channels::kSystemReset, [&](const mbot_lcm_msgs::mbot_slam_reset_t& m) {
    std::optional<OccupancyGrid> new_map;
    std::string error;
    if (!m.slam_map_location.empty() && mode_from_code(m.slam_mode) != Mode::kInvalid) {
      try {
        new_map = load_map_file(m.slam_map_location);
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    node.on_reset(m, new_map ? &*new_map : nullptr, error);
  });
  spdlog::info("mbot_slam: {} on {}", mode_name(node.slam().mode()), resolve_lcm_url(o.lcm_url));
  while (!stop) {
    bus.handle_timeout(100);
    node.tick(now_utime());
    SlamNodeOutput out = node.take_output();
    for (const auto& p : out.poses) bus.publish(channels::kSlamPose, p);
    for (const auto& p : out.particles) bus.publish(channels::kSlamParticles, p);
    if (out.status) bus.publish(channels::kSlamStatus, *out.status);
    if (out.map) bus.publish(channels::kSlamMap, *out.map);
    for (const std::string& line : out.log) spdlog::info("mbot_slam: {}", line);
    if (out.relocalized) {
      write_relocalized_pose(o.relocalization_file.empty() ? "relocalized_pose.txt" : o.relocalization_file, *out.relocalized);
    }
    if (out.checkpoint_due) {
      try {
        const SlamSystem& s = node.slam();
        save_checkpoint(o.state_dir, {s.pose(), s.odometry_at_pose().pose, s.map()});
      } catch (const std::exception& e) {
        spdlog::error("mbot_slam: checkpoint failed: {}", e.what());
      }
    }
  }
  if (!o.save_map.empty()) {
    save_map_file(o.save_map, crop_to_observed(node.slam().map(), 4));
    spdlog::info("mbot_slam: saved the map to {}", o.save_map);
  } else {
    spdlog::info("mbot_slam: map not saved (--save-map FILE saves it on exit)");
  }
  return 0;
}

}  // namespace botlab::slam
