#include <gtest/gtest.h>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/channels.hpp"
#include "common/conversions.hpp"
#include "common/lcm_log.hpp"
#include "slam/replay.hpp"
#include "synthetic_world.hpp"

namespace botlab::slam {
namespace {

namespace fs = std::filesystem;

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("botlab_replay_" + name + "_" + std::to_string(getpid()));
}

mbot_lcm_msgs::pose2D_t to_msg(const StampedPose& p) { return to_lcm(p.pose, p.utime); }

/// The synthetic room's log as an LCM log: odometry, TRUE_POSE and LIDAR in time order (or only
/// some of them).
void write_log(const fs::path& path, const testing::SyntheticLog& log, bool lidar, bool odometry) {
  LogWriter w(path.string());
  size_t k = 0;
  for (const LaserScan& s : log.scans) {
    while (k < log.odometry.size() && log.odometry[k].utime <= s.end_time()) {
      if (odometry) w.write_message(log.odometry[k].utime, channels::kOdometry, to_msg(log.odometry[k]));
      w.write_message(log.truth[k].utime, channels::kTruePose, to_msg(log.truth[k]));
      ++k;
    }
    if (lidar) w.write_message(s.end_time() + 1, channels::kLidar, testing::to_lidar(s));
  }
}

TEST(Replay, WritesEveryOutputAndAReportThatCountsTheLog) {
  const OccupancyGrid world = testing::make_world(0.05);
  testing::SyntheticOptions o;
  o.duration = 6.0;
  const testing::SyntheticLog log = testing::make_log(world, o);
  const fs::path lcm = temp("log.lcm"), out = temp("out");
  write_log(lcm, log, true, true);
  ReplayOptions r;
  r.log = lcm.string();
  r.output_dir = out.string();
  r.initial_pose_from_truth = true;
  r.quiet = true;
  SlamParams p = testing::world_slam_params(0.05, 100);
  ASSERT_EQ(replay_log(r, p, std::nullopt), 0);
  for (const char* f : {"map.map", "map.png", "trajectory.tum", "report.json"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto j = nlohmann::json::parse(std::ifstream(out / "report.json"));
  EXPECT_EQ(j["channels"]["LIDAR"].get<int64_t>(), static_cast<int64_t>(log.scans.size()));
  EXPECT_EQ(j["updates"].get<int64_t>(), static_cast<int64_t>(log.scans.size()));
  EXPECT_EQ(j["mode"].get<std::string>(), "full_slam");
  EXPECT_FALSE(j["dropped"]["log_truncated"].get<bool>());
  const LogSurvey s = survey_log(lcm.string(), 0.0);
  EXPECT_EQ(static_cast<int64_t>(s.truth.size()), s.channel_counts.at(channels::kTruePose));
  EXPECT_EQ(s.first_lidar, log.scans.front().end_time());
  fs::remove_all(out);
  fs::remove(lcm);
}

TEST(Replay, ALogWithoutWhatTheModeNeedsIsAClearErrorAndNoOutput) {
  const OccupancyGrid world = testing::make_world(0.05);
  testing::SyntheticOptions o;
  o.duration = 3.0;
  const testing::SyntheticLog log = testing::make_log(world, o);
  const SlamParams p = testing::world_slam_params(0.05, 50);
  const fs::path no_lidar = temp("nolidar.lcm"), no_odometry = temp("noodom.lcm"), out = temp("none");
  write_log(no_lidar, log, false, true);
  write_log(no_odometry, log, true, false);
  ReplayOptions r;
  r.output_dir = out.string();
  r.quiet = true;
  r.log = no_lidar.string();
  EXPECT_EQ(replay_log(r, p, std::nullopt), 2);
  r.log = no_odometry.string();
  EXPECT_EQ(replay_log(r, p, std::nullopt), 2);  // full SLAM needs odometry
  EXPECT_FALSE(fs::exists(out));
  r.mode = Mode::kMappingOnly;                    // mapping needs poses: TRUE_POSE is there
  EXPECT_EQ(replay_log(r, p, std::nullopt), 0);
  EXPECT_TRUE(fs::exists(out / "map.map"));
  fs::remove_all(out);
  fs::remove(no_lidar);
  fs::remove(no_odometry);
}

}  // namespace
}  // namespace botlab::slam
