#include "sim/offline.hpp"

#include <cmath>
#include <stdexcept>

#include "common/channels.hpp"
#include "common/conversions.hpp"
#include "common/robot_model.hpp"
#include "common/lcm_codec.hpp"
#include "motion/paths.hpp"

namespace botlab::sim {

std::set<std::string> log_channels() {
  namespace ch = channels;
  return {ch::kLidar, ch::kOdometry, ch::kImu, ch::kEncoders, ch::kVel, ch::kVelCmd, ch::kTimesync, ch::kTruePose};
}

OfflineResult run_offline(const OfflineScenario& scenario, const SimParams& params, const LidarParams& lidar,
                          const motion::MotionNodeParams& motion_params, World world,
                          std::unique_ptr<SimulatedRobot> robot, const MessageSink& sink) {
  if (!(params.timesync_hz > 0.0) || !(motion_params.command_rate_hz > 0.0) || !(scenario.duration_s > 0.0)) {
    throw std::invalid_argument("offline run needs positive timesync_hz, command_rate_hz and duration");
  }
  const RobotModel& model = default_robot_model();
  SimCore core(params, lidar, std::move(world), std::move(robot), model.lidar_mount, model.footprint_radius);
  motion::MotionNode node(motion_params);
  OfflineResult result;

  auto emit = [&](int64_t t, const char* channel, const auto& msg) {
    if (!scenario.channels.empty() && !scenario.channels.count(channel)) return;
    ++result.messages[channel];
    if (sink) sink(t, channel, encode_message(msg));
  };

  const int64_t start = params.start_utime;
  const auto us = [](double s) { return static_cast<int64_t>(std::llround(s * 1e6)); };
  const int64_t timesync_period = us(1.0 / params.timesync_hz);
  const int64_t command_period = us(1.0 / motion_params.command_rate_hz);
  const int64_t end = start + us(scenario.duration_s);
  int64_t next_timesync = start;
  int64_t next_command = start;
  const int64_t path_time = start + us(scenario.path_at_s);
  bool path_sent = !scenario.make_path;
  int64_t linger_until = -1;
  Pose2D odometry{};

  while (core.now() < end) {
    const int64_t t = core.now();
    if (t >= next_timesync) {
      mbot_lcm_msgs::timestamp_t sync;
      sync.utime = t;
      emit(t, channels::kTimesync, sync);
      core.robot().on_timesync(sync);
      node.on_timesync(sync, t);
      next_timesync += timesync_period;
    }
    if (!path_sent && t >= path_time && node.synced()) {
      const auto path = motion::to_path_message(scenario.make_path(odometry), t);
      emit(t, channels::kControllerPath, path);
      if (const auto ack = node.on_path(path, t)) emit(t, channels::kMessageConfirm, *ack);
      path_sent = true;
    }
    if (t >= next_command) {
      if (const auto cmd = node.tick(t)) {
        emit(t, channels::kVelCmd, *cmd);
        core.robot().on_velocity_command(*cmd);
      }
      next_command += command_period;
    }

    const StepOutput out = core.step();
    const int64_t t1 = core.now();
    const RobotTelemetry& tel = core.robot().telemetry();
    if (tel.valid) {
      emit(t1, channels::kEncoders, tel.encoders);
      emit(t1, channels::kOdometry, tel.odometry);
      emit(t1, channels::kImu, tel.imu);
      emit(t1, channels::kVel, tel.vel);
      node.on_odometry(tel.odometry, t1);
      odometry = from_lcm(tel.odometry);
    }
    for (const auto& scan : out.scans) emit(t1, channels::kLidar, scan);
    if (out.true_pose) {
      emit(t1, channels::kTruePose, *out.true_pose);
      if (scenario.steer_on_truth) node.on_slam_pose(*out.true_pose, t1);
    }

    if (path_sent && scenario.make_path && !result.path_done && node.controller().done()) {
      result.path_done = true;
      result.path_done_at_s = static_cast<double>(t1 - start) * 1e-6;
      linger_until = t1 + us(scenario.linger_s);
    }
    if (!scenario.make_path && linger_until < 0) {
      // Standing still: run for the whole duration.
    } else if (linger_until >= 0 && t1 >= linger_until) {
      break;
    }
  }
  result.sim_seconds = static_cast<double>(core.now() - start) * 1e-6;
  result.collisions = core.collisions();
  result.final_true_pose = core.robot().true_pose();
  result.final_odometry = odometry;
  return result;
}

}  // namespace botlab::sim
