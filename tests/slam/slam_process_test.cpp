// mbot_slam as a process: bad input (logs without odometry or lidar, out-of-order and duplicated
// timestamps, garbage ranges and undecodable messages, a truncated log, a corrupt map file,
// absurd parameters) gives a clear error or a counted skip; and the live LCM mode publishes
// SLAM_POSE, SLAM_STATUS and SLAM_MAP and obeys MBOT_SYSTEM_RESET after --listen-for-mode.
#include <gtest/gtest.h>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/mbot_slam_reset_t.hpp>
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/slam_status_t.hpp>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>

#include "common/channels.hpp"
#include "common/conversions.hpp"
#include "common/lcm_bus.hpp"
#include "common/lcm_log.hpp"
#include "common/map_file.hpp"
#include "run_helpers.hpp"
#include "synthetic_world.hpp"

namespace botlab::slam::testing {
namespace {

// A synthetic log in the given world; `mutate` may damage it.
std::string write_log(const std::string& name, bool odometry, bool lidar, bool damage = false) {
  const OccupancyGrid world = make_world(0.05);
  SyntheticOptions o;
  o.duration = 6.0;
  const SyntheticLog log = make_log(world, o);
  const std::string path = temp_dir(name + ".lcm");
  LogWriter w(path);
  size_t oi = 0;
  int k = 0;
  for (const LaserScan& scan : log.scans) {
    while (oi < log.odometry.size() && log.odometry[oi].utime <= scan.end_time() + 20000) {
      if (odometry) {
        w.write_message(log.odometry[oi].utime, channels::kOdometry, to_lcm(log.odometry[oi].pose, log.odometry[oi].utime));
        if (damage && oi % 10 == 0) {  // duplicate and out-of-order odometry
          w.write_message(log.odometry[oi].utime, channels::kOdometry, to_lcm(log.odometry[oi].pose, log.odometry[oi].utime));
          if (oi > 5) w.write_message(log.odometry[oi].utime, channels::kOdometry, to_lcm(log.odometry[oi - 5].pose, log.odometry[oi - 5].utime));
        }
      }
      w.write_message(log.truth[oi].utime, channels::kTruePose, to_lcm(log.truth[oi].pose, log.truth[oi].utime));
      ++oi;
    }
    if (!lidar) continue;
    auto msg = to_lidar(scan);
    if (damage && ++k % 5 == 0) {
      for (size_t i = 0; i < msg.ranges.size(); i += 3) msg.ranges[i] = std::numeric_limits<float>::quiet_NaN();
      for (size_t i = 1; i < msg.ranges.size(); i += 7) msg.ranges[i] = -3.0f;
      for (size_t i = 2; i < msg.ranges.size(); i += 11) msg.ranges[i] = 1e9f;
    }
    w.write_message(scan.end_time(), channels::kLidar, msg);
    if (damage && k % 7 == 0) {
      w.write_message(scan.end_time(), channels::kLidar, msg);  // the same scan again
      const uint8_t junk[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20};
      w.write(scan.end_time(), channels::kLidar, junk, sizeof junk);  // undecodable
    }
  }
  return path;
}

TEST(MbotSlamBadInput, LogWithoutOdometryOrLidarIsAClearError) {
  const auto no_odom = write_log("no_odom", false, true);
  CommandResult r = run_command(kBin + "/mbot_slam --replay " + no_odom + " --output-dir " + temp_dir("o1"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no MBOT_ODOMETRY"), std::string::npos) << r.output;
  // Mapping-only does not need odometry: it uses TRUE_POSE.
  r = run_command(kBin + "/mbot_slam --replay " + no_odom + " --mapping-only --quiet --output-dir " + temp_dir("o1m"));
  EXPECT_EQ(r.status, 0) << r.output;
  const auto no_lidar = write_log("no_lidar", true, false);
  r = run_command(kBin + "/mbot_slam --replay " + no_lidar + " --output-dir " + temp_dir("o2"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no LIDAR"), std::string::npos) << r.output;
  r = run_command(kBin + "/mbot_slam --replay /nonexistent.lcm --output-dir " + temp_dir("o3"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("/nonexistent.lcm"), std::string::npos) << r.output;
}

TEST(MbotSlamBadInput, DamagedMessagesAreCountedAndSkipped) {
  const auto path = write_log("damaged", true, true, true);
  const std::string out = temp_dir("damaged_out");
  const CommandResult r = run_command(kBin + "/mbot_slam --replay " + path + " --quiet --num-particles 200 --output-dir " + out +
                          " --mapping.width_m 8 --mapping.height_m 8 --mapping.origin_x -4 --mapping.origin_y -4 --initial-pose -1.5,-1,0");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto rep = read_json(out + "/report.json");
  EXPECT_GT(rep["dropped"]["odometry_rejected"].get<int>(), 10);
  EXPECT_GT(rep["dropped"]["scans_out_of_order"].get<int>(), 3);
  EXPECT_GT(rep["dropped"]["decode_failures"]["LIDAR"].get<int>(), 3);
  EXPECT_GT(rep["dropped"]["invalid_rays"].get<int>(), 100);
  EXPECT_GT(rep["updates"].get<int>(), 30);
  // The pose stays sane despite the damage.
  const auto traj = read_file(out + "/trajectory.tum");
  EXPECT_EQ(traj.find("nan"), std::string::npos);
  // A log cut in the middle of a message is processed up to the cut and reported.
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size / 2 + 3);
  const CommandResult t = run_command(kBin + "/mbot_slam --replay " + path + " --quiet --output-dir " + out);
  ASSERT_EQ(t.status, 0) << t.output;
  EXPECT_TRUE(read_json(out + "/report.json")["dropped"]["log_truncated"].get<bool>());
}

TEST(MbotSlamBadInput, CorruptMapAndAbsurdParameters) {
  const std::string bad_map = temp_dir("bad.map");
  { std::ofstream(bad_map) << "0 0 10 10 0.05\n1 2 3 banana\n"; }
  const auto log = write_log("for_map", true, true);
  CommandResult r = run_command(kBin + "/mbot_slam --replay " + log + " --localization-only --map " + bad_map + " --output-dir " + temp_dir("m"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(bad_map), std::string::npos) << r.output;
  r = run_command(kBin + "/mbot_slam --replay " + log + " --localization-only --output-dir " + temp_dir("m"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--map"), std::string::npos) << r.output;
  for (const char* bad : {"--num-particles 0", "--num-particles -5", "--hit-odds 1000", "--mapping.meters_per_cell 0",
                                 "--sensor.sigma_hit -1", "--mapping.width_m 1e9", "--sensor.ray_stride 0", "--num-particles abc"}) {
    r = run_command(kBin + "/mbot_slam --replay " + log + " " + std::string(bad) + " --output-dir " + temp_dir("m"));
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_FALSE(r.output.empty()) << bad;
    EXPECT_EQ(r.output.find("terminate"), std::string::npos) << bad << ": " << r.output;
  }
}

TEST(MbotSlamLive, PublishesAndObeysSystemReset) {
  const std::string url = "udpm://239.255.76.67:7741?ttl=0";
  const OccupancyGrid world = make_world(0.05);
  const std::string map_path = temp_dir("live.map");
  save_map_file(map_path, world);
  LcmBus bus(url);
  std::mutex mu;
  std::vector<int> modes;
  std::atomic<int> poses{0}, maps{0};
  bus.subscribe<mbot_lcm_msgs::slam_status_t>(channels::kSlamStatus, [&](const mbot_lcm_msgs::slam_status_t& s) {
    std::lock_guard<std::mutex> lock(mu);
    modes.push_back(s.slam_mode);
  });
  bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kSlamPose, [&](const mbot_lcm_msgs::pose2D_t&) { ++poses; });
  bus.subscribe<mbot_lcm_msgs::occupancy_grid_t>(channels::kSlamMap, [&](const mbot_lcm_msgs::occupancy_grid_t&) { ++maps; });
  Child slam({kBin + "/mbot_slam", "--lcm-url", url, "--listen-for-mode", "--num-particles", "100", "--mapping.width_m", "8",
              "--mapping.height_m", "8", "--mapping.origin_x", "-4", "--mapping.origin_y", "-4", "--initial-pose", "-1.5,-1,0"});
  auto last_mode = [&] {
    std::lock_guard<std::mutex> lock(mu);
    return modes.empty() ? -1000 : modes.back();
  };
  ASSERT_TRUE(wait_for([&] { bus.handle_timeout(10); return last_mode() == 99; }, 10.0)) << "no idle SLAM_STATUS";
  mbot_lcm_msgs::mbot_slam_reset_t reset;
  reset.utime = 1;
  reset.slam_mode = 3;
  reset.slam_map_location = "";
  reset.retain_pose = false;
  bus.publish(channels::kSystemReset, reset);
  ASSERT_TRUE(wait_for([&] { bus.handle_timeout(10); return last_mode() == 3; }, 10.0)) << "mode did not switch to full SLAM";
  // Feed a synthetic drive.
  SyntheticOptions o;
  o.duration = 4.0;
  const SyntheticLog log = make_log(world, o);
  size_t oi = 0;
  for (const LaserScan& scan : log.scans) {
    while (oi < log.odometry.size() && log.odometry[oi].utime <= scan.end_time() + 20000) {
      bus.publish(channels::kOdometry, to_lcm(log.odometry[oi].pose, log.odometry[oi].utime));
      ++oi;
    }
    bus.publish(channels::kLidar, to_lidar(scan));
    bus.handle_timeout(5);
  }
  EXPECT_TRUE(wait_for([&] { bus.handle_timeout(10); return poses > 10 && maps > 0; }, 10.0))
      << "poses " << poses << " maps " << maps;
  // Localization on a map file named in the reset.
  reset.slam_mode = 2;
  reset.slam_map_location = map_path;
  bus.publish(channels::kSystemReset, reset);
  EXPECT_TRUE(wait_for([&] { bus.handle_timeout(10); return last_mode() == 2; }, 10.0));
  // An unknown mode is refused; the process keeps running in its mode.
  reset.slam_mode = 42;
  bus.publish(channels::kSystemReset, reset);
  const int before = static_cast<int>(modes.size());
  EXPECT_TRUE(wait_for([&] { bus.handle_timeout(10); std::lock_guard<std::mutex> l(mu); return static_cast<int>(modes.size()) > before + 1; }, 10.0));
  EXPECT_EQ(last_mode(), 2);
  EXPECT_EQ(slam.stop(), 0);
}

}  // namespace
}  // namespace botlab::slam::testing
