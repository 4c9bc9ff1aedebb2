// mbot_motion_controller: follows CONTROLLER_PATH with the carrot controller and publishes
// MBOT_VEL_CMD (see motion/motion_node.hpp for the behaviour). Every command passes the LIDAR
// safety layer (motion/safety_layer.hpp, section motion.safety) and the stuck detector
// (motion/stuck_detector.hpp, motion.stuck: odometry moving while MBOT_IMU's gyro and LIDAR show
// no motion stops the robot for a while and warns). Prints the path's progress every 2 s.
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/mbot_imu_t.hpp>
#include <mbot_lcm_msgs/mbot_message_received_t.hpp>

#include <atomic>
#include <csignal>
#include <spdlog/spdlog.h>

#include "common/channels.hpp"
#include "common/cli.hpp"
#include "common/lcm_bus.hpp"
#include "common/params.hpp"
#include "common/robot_model.hpp"
#include "common/run_main.hpp"
#include "common/time.hpp"
#include "motion/motion_node.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  using namespace botlab;
  botlab::cli::App app{"mbot_motion_controller: carrot-following path controller (CONTROLLER_PATH -> MBOT_VEL_CMD)"};
  std::string url;
  add_lcm_url_option(app, url);
  double duration_s = 0.0;
  app.add_option("--duration", duration_s, "exit after this many seconds (0 = run until SIGINT/SIGTERM)");
  motion::MotionNodeParams params;
  params::Binder binder(app);
  binder.bind("motion", params);
  return run_main(app, argc, argv, "mbot_motion_controller", [&] {
    try {
      if (!binder.apply()) return 0;
    } catch (const params::ParamError& e) {
      spdlog::error("{}", e.what());
      return 2;
    }
    if (!(params.command_rate_hz >= 1.0 && params.command_rate_hz <= 1000.0)) {
      spdlog::error("motion.command_rate_hz must be in [1, 1000], got {}", params.command_rate_hz);
      return 2;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);

    LcmBus bus(resolve_lcm_url(url));
    motion::MotionNode node(params);
    const RobotModel& robot = default_robot_model();
    const motion::SafetyLayer safety(params.safety, robot.footprint_radius);
    motion::StuckDetector stuck(params.stuck);
    motion::BlindRingMemory blind_ring(params.safety.blind_ring, robot.lidar_mount);
    Pose2D odometry;
    bool have_odometry = false;
    int64_t blind_points_used = 0;
    std::vector<Point2> scan, checked;
    bool have_scan = false;
    int64_t scan_utime = 0, scans = 0;
    int64_t stop_ticks = 0, slow_ticks = 0, stale_ticks = 0, stuck_ticks = 0;
    bus.subscribe<mbot_lcm_msgs::lidar_t>(channels::kLidar, [&](const mbot_lcm_msgs::lidar_t& msg) {
      const int64_t now = now_utime();
      scan = motion::scan_points(msg, robot.lidar_mount);
      // The scan's own stamp when it is plausible (host clock), else its arrival.
      scan_utime = (msg.utime <= now && now - msg.utime < 2'000'000) ? msg.utime : now;
      if (have_odometry) blind_ring.add_scan(scan, odometry, now);
      have_scan = true;
      ++scans;
      if (stuck.on_scan(scan, now)) {
        spdlog::warn("stuck: the wheels moved {:.2f} m but the LIDAR scans show no motion ({:.0f} % of the scan fits "
                     "standing still, {:.0f} % fewer the odometry's motion): stopping for {} s ({} detections)",
                     stuck.last_odometry_distance(), 100.0 * stuck.last_still_inliers(), 100.0 * stuck.last_evidence(),
                     params.stuck.hold_s, stuck.detections());
      }
    });
    bus.subscribe<mbot_lcm_msgs::mbot_imu_t>(channels::kImu, [&](const mbot_lcm_msgs::mbot_imu_t& m) {
      stuck.on_gyro(m.gyro[2], now_utime());
    });
    bus.subscribe<mbot_lcm_msgs::path2D_t>(channels::kControllerPath, [&](const mbot_lcm_msgs::path2D_t& path) {
      const auto ack = node.on_path(path, now_utime());
      if (ack) bus.publish(channels::kMessageConfirm, *ack);
    });
    bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kSlamPose,
                                           [&](const mbot_lcm_msgs::pose2D_t& p) { node.on_slam_pose(p, now_utime()); });
    bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kOdometry, [&](const mbot_lcm_msgs::pose2D_t& p) {
      node.on_odometry(p, now_utime());
      stuck.on_odometry(Pose2D{p.x, p.y, p.theta}, now_utime());
      odometry = Pose2D{p.x, p.y, p.theta};
      have_odometry = true;
    });
    bus.subscribe<mbot_lcm_msgs::timestamp_t>(channels::kTimesync, [&](const mbot_lcm_msgs::timestamp_t& t) {
      node.on_timesync(t, now_utime());
    });

    spdlog::info("mbot_motion_controller: subscribed on {}, waiting for MBOT_TIMESYNC", resolve_lcm_url(url));
    const int64_t period_us = static_cast<int64_t>(1e6 / params.command_rate_hz);
    const int64_t start = monotonic_us();
    int64_t next_tick = start;
    int64_t next_progress = start;
    bool reported_done = true;
    while (!g_stop) {
      const int64_t now_mono = monotonic_us();
      if (duration_s > 0.0 && static_cast<double>(now_mono - start) > duration_s * 1e6) break;
      if (now_mono >= next_tick) {
        const int64_t now = now_utime();
        if (auto cmd = node.tick(now)) {
          if (stuck.stop_active(now)) {
            if (cmd->vx != 0.0f || cmd->wz != 0.0f) ++stuck_ticks;
            cmd->vx = 0.0f;
            cmd->wz = 0.0f;
          } else {
            const double age = static_cast<double>(now - scan_utime) * 1e-6;
            // The current scan plus what it cannot see: remembered points inside the blind ring.
            const std::vector<Point2>* points = have_scan ? &scan : nullptr;
            const std::vector<Point2> blind = have_odometry ? blind_ring.blind_points(odometry, now) : std::vector<Point2>{};
            if (points != nullptr && !blind.empty()) {
              checked = scan;
              checked.insert(checked.end(), blind.begin(), blind.end());
              points = &checked;
              ++blind_points_used;
            }
            const motion::SafetyResult r = safety.limit(motion::VelocityCommand{cmd->vx, cmd->wz}, points, age);
            if (r.zone == motion::SafetyZone::kStop) {
              if (stop_ticks++ % 50 == 0) spdlog::warn("safety stop: obstacle {:.3f} m ahead ({} stop ticks)", r.gap, stop_ticks);
            } else if (r.zone == motion::SafetyZone::kSlowdown && r.limited) {
              ++slow_ticks;
            } else if (r.zone == motion::SafetyZone::kStale) {
              if (stale_ticks++ % 250 == 0)
                spdlog::warn("safety: no recent LIDAR scan ({} ticks, {})", stale_ticks,
                             params.safety.stale_scan_stops ? "forward motion stopped" : "commands passed unchecked");
            }
            cmd->vx = static_cast<float>(r.command.v);
          }
          bus.publish(channels::kVelCmd, *cmd);
        }
        if (now_mono >= next_progress) {
          next_progress = now_mono + 2'000'000;
          const auto& c = node.controller();
          const auto pose = node.current_pose(now);
          if (c.has_path() && !c.done() && pose) {
            spdlog::info("path {:.2f} / {:.2f} m, pose ({:.3f}, {:.3f}, {:.3f}) [{}]; safety {} stop, {} slow-down ticks; "
                         "stuck {}",
                         c.progress(), c.path_length(), pose->x, pose->y, pose->theta,
                         node.using_slam(now) ? "SLAM" : "odometry", stop_ticks, slow_ticks, stuck.detections());
          }
          if (c.done() && !reported_done) spdlog::info("path done ({:.2f} m)", c.path_length());
          reported_done = c.done();
        }
        next_tick += period_us;
        if (next_tick < now_mono) next_tick = now_mono + period_us;  // fell behind: do not burst
        continue;
      }
      const int wait_ms = static_cast<int>((next_tick - now_mono + 999) / 1000);
      if (bus.handle_timeout(wait_ms) < 0 && !g_stop) {
        spdlog::error("LCM handle failed");
        return 1;
      }
    }
    if (node.synced()) {  // leave the robot stopped
      mbot_lcm_msgs::twist2D_t zero{};
      zero.utime = now_utime();
      bus.publish(channels::kVelCmd, zero);
    }
    spdlog::info("mbot_motion_controller: {} paths accepted, {} rejected, {} undecodable messages",
                 node.paths_accepted(), node.rejected_paths(), bus.total_decode_failures());
    spdlog::info("mbot_motion_controller: {} scans; safety: {} stop, {} slow-down, {} stale ticks, {} ticks with "
                 "remembered points in the lidar's blind ring; stuck: {} detections, {} ticks held",
                 scans, stop_ticks, slow_ticks, stale_ticks, blind_points_used, stuck.detections(), stuck_ticks);
    return 0;
  });
}
