#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "common/channels.hpp"
#include "common/lcm_log.hpp"
#include "common/robot_model.hpp"
#include "motion/paths.hpp"
#include "sim/offline.hpp"
#include "sim/scenarios.hpp"
#include "firmware/control/calibration.hpp"
#include "sim/firmware_robot.hpp"
#include "sim/sim_core.hpp"
#include "sim/square_figures.hpp"

using namespace botlab;
using namespace botlab::sim;

namespace {

struct Recorded {
  int64_t t;
  std::string channel;
  std::vector<uint8_t> data;
  bool operator==(const Recorded&) const = default;
};

std::vector<Recorded> record(const Scenario& s) {
  std::vector<Recorded> out;
  run_scenario(s, [&out](int64_t t, const std::string& c, const std::vector<uint8_t>& d) { out.push_back({t, c, d}); });
  return out;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("botlab_sim_" + name)).string();
}

}  // namespace

TEST(Offline, SameSeedSameMessagesOtherSeedOtherMessages) {
  Scenario s = make_scenario("drive_square", BOTLAB_DATA_DIR);
  s.run.duration_s = 4.0;
  const auto a = record(s);
  const auto b = record(s);
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "two runs of the same scenario differ";
  Scenario other = s;
  other.sim.seed += 1;  // robot noise (gyro, slip)
  EXPECT_FALSE(record(other) == a);
  Scenario other_lidar = s;
  other_lidar.lidar.seed += 1;
  EXPECT_FALSE(record(other_lidar) == a);
}

TEST(Offline, CommittedLogsRegenerateIdentically) {
  for (const std::string& name : scenario_names()) {
    const std::string committed = std::string(BOTLAB_REPO_DIR) + "/logs/" + name + ".log";
    ASSERT_TRUE(std::filesystem::exists(committed)) << committed;
    const std::string fresh = temp_path(name + ".log");
    write_scenario_log(make_scenario(name, BOTLAB_DATA_DIR), fresh);
    bool truncated = true;
    const auto want = read_log(committed, &truncated);
    EXPECT_FALSE(truncated);
    const auto got = read_log(fresh);
    ASSERT_EQ(got.size(), want.size()) << name << ": the simulation changed; run logs/regenerate.sh";
    for (size_t i = 0; i < got.size(); ++i) {
      ASSERT_EQ(got[i].channel, want[i].channel) << name << " event " << i;
      ASSERT_EQ(got[i].timestamp, want[i].timestamp) << name << " event " << i;
      ASSERT_EQ(got[i].data, want[i].data) << name << " event " << i << " on " << got[i].channel
                                           << ": the simulation changed (firmware, plant, lidar or controller);"
                                              " regenerate the logs with logs/regenerate.sh and commit them";
    }
    EXPECT_LT(std::filesystem::file_size(committed), 10'000'000u) << name;
    std::filesystem::remove(fresh);
  }
}

TEST(Offline, LogChannelsAndRates) {
  for (const std::string& name : scenario_names()) {
    const auto events = read_log(std::string(BOTLAB_REPO_DIR) + "/logs/" + name + ".log");
    ASSERT_FALSE(events.empty());
    const double seconds = static_cast<double>(events.back().timestamp - events.front().timestamp) * 1e-6;
    std::map<std::string, int64_t> count;
    for (const auto& e : events) ++count[e.channel];
    EXPECT_EQ(count.size(), log_channels().size()) << name;
    const std::map<std::string, double> rate = {
        {channels::kLidar, 7.0},        {channels::kOdometry, 220.0}, {channels::kImu, 220.0},
        {channels::kEncoders, 220.0},   {channels::kVel, 220.0},      {channels::kVelCmd, 25.0},
        {channels::kTimesync, 1.0},     {channels::kTruePose, 100.0}};
    for (const auto& [channel, hz] : rate) {
      EXPECT_NEAR(static_cast<double>(count[channel]) / seconds, hz, 0.05 * hz + 0.1) << name << " " << channel;
    }
    // Every lidar scan decodes, ascends counter-clockwise and has the stride-4 size (or all rays).
    const bool full = name.find("full_rays") != std::string::npos;
    for (const auto& e : events) {
      if (e.channel != channels::kLidar) continue;
      const auto scan = e.decode<mbot_lcm_msgs::lidar_t>();
      ASSERT_TRUE(scan.has_value());
      EXPECT_NEAR(scan->num_ranges, full ? 1143 : 286, 2);
      EXPECT_TRUE(std::is_sorted(scan->thetas.begin(), scan->thetas.end()));
    }
  }
}

TEST(Offline, DriveSquareFourLoopsFigures2And3) {
  const Scenario s = make_scenario("drive_square", BOTLAB_DATA_DIR);
  const std::string log = temp_path("square.lcm");
  const OfflineResult r = write_scenario_log(s, log);
  EXPECT_TRUE(r.path_done);
  EXPECT_EQ(r.collisions, 0);
  const SquareTraces t = read_square_traces(log);
  EXPECT_FALSE(t.truncated);
  const SquareFigures f = analyse_square(t, Pose2D{}, 1.0);
  EXPECT_EQ(f.loops, 4);
  // Report Fig. 2: the loops overlap closely; Fig. 3: nearly constant speed on the sides.
  EXPECT_LT(f.max_loop_distance_odometry, 0.1);
  EXPECT_LT(f.max_loop_distance_true, 0.2);
  EXPECT_GT(f.max_loop_distance_true, 0.0);
  EXPECT_GT(f.straight_samples, 1000);
  EXPECT_NEAR(f.speed_mean, s.motion.carrot.max_speed, 0.02);
  EXPECT_LT(f.speed_std, 0.01);
  EXPECT_NEAR(f.true_speed_mean, s.motion.carrot.max_speed, 0.02);
  EXPECT_LT(f.true_speed_max - f.true_speed_min, 0.05);
  const std::string fig2 = temp_path("fig2.png"), fig3 = temp_path("fig3.png");
  plot_square_figures(t, Pose2D{}, 1.0, fig2, fig3);
  EXPECT_GT(std::filesystem::file_size(fig2), 1000u);
  EXPECT_GT(std::filesystem::file_size(fig3), 1000u);
  std::filesystem::remove(log);
}

TEST(Offline, TruncatedLogIsReportedNotFatal) {
  const std::string committed = std::string(BOTLAB_REPO_DIR) + "/logs/drive_square.log";
  const std::string cut = temp_path("cut.lcm");
  {
    // Drop the last 7 bytes: the log now ends in the middle of its last event.
    std::ifstream in(committed, std::ios::binary);
    std::vector<char> bytes(std::filesystem::file_size(committed) - 7);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(cut, std::ios::binary).write(bytes.data(), in.gcount());
  }
  const SquareTraces t = read_square_traces(cut);
  EXPECT_TRUE(t.truncated);
  EXPECT_FALSE(t.odometry.empty());
  EXPECT_THROW(read_square_traces(temp_path("does_not_exist.lcm")), LogError);
  std::filesystem::remove(cut);
}

TEST(Offline, IdealRobotFollowsPathInVectorRoom) {
  SimParams params;
  OfflineScenario run;
  run.duration_s = 30.0;
  run.make_path = [](const Pose2D& odom) { return motion::waypoint_path(odom, {{1.0, 0.0}, {1.0, 1.0}}); };
  const World room = parse_world_text("box 0.5 0.5 3 3\n");
  const OfflineResult r = run_offline(run, params, LidarParams{}, motion::MotionNodeParams{}, room,
                                      std::make_unique<IdealRobot>(Pose2D{}), nullptr);
  EXPECT_TRUE(r.path_done);
  EXPECT_NEAR(r.final_true_pose.x, 1.0, 0.05);
  EXPECT_NEAR(r.final_true_pose.y, 1.0, 0.05);
  EXPECT_GT(r.messages.at(channels::kLidar), 10);
}

TEST(Offline, WallsStopTheRobot) {
  SimParams params;
  OfflineScenario run;
  run.duration_s = 8.0;
  run.make_path = [](const Pose2D& odom) { return motion::waypoint_path(odom, {{3.0, 0.0}}); };
  const World room = parse_world_text("box 0 0 2 2\n");  // wall at x = 1
  const OfflineResult r = run_offline(run, params, LidarParams{}, motion::MotionNodeParams{}, room,
                                      std::make_unique<IdealRobot>(Pose2D{}), nullptr);
  EXPECT_GT(r.collisions, 0);
  EXPECT_LT(r.final_true_pose.x, 1.0 - 0.9 * default_robot_model().footprint_radius);
  EXPECT_GT(r.final_odometry.x, r.final_true_pose.x) << "ideal odometry keeps counting (wheels spin)";
}

// The maze explorer's kidnapping: SIM_TELEPORT moves the true pose only.
TEST(SimCoreTeleport, MovesTheTruePoseButNotTheOdometry) {
  SimParams params;
  const World room = parse_world_text("box 0 0 4 4\n");  // walls at x, y = +-2
  const double r = default_robot_model().footprint_radius;
  // The simulator's robot (the firmware's odometry from the encoders), standing still.
  SimCore core(params, LidarParams{}, room,
               std::make_unique<FirmwareRobot>(plant::PlantParams{}, firmware::FirmwareParams{},
                                               firmware::table2_calibration(), Pose2D{}, 1),
               Pose2D{}, r);
  for (int i = 0; i < 10; ++i) core.step();
  const auto odometry_before = core.robot().telemetry().odometry;
  ASSERT_TRUE(core.teleport(Pose2D{1.0, -1.0, 4.0}));
  EXPECT_DOUBLE_EQ(core.robot().true_pose().x, 1.0);
  EXPECT_DOUBLE_EQ(core.robot().true_pose().y, -1.0);
  EXPECT_NEAR(core.robot().true_pose().theta, 4.0 - 2 * M_PI, 1e-12);
  core.step();
  EXPECT_NEAR(core.robot().telemetry().odometry.x, odometry_before.x, 1e-9);
  EXPECT_NEAR(core.robot().telemetry().odometry.y, odometry_before.y, 1e-9);
  EXPECT_NEAR(core.robot().true_pose().x, 1.0, 1e-6);
}

TEST(SimCoreTeleport, RefusesWallsAndNonFinitePoses) {
  SimParams params;
  const World room = parse_world_text("box 0 0 4 4\n");
  const double r = default_robot_model().footprint_radius;
  SimCore core(params, LidarParams{}, room, std::make_unique<IdealRobot>(Pose2D{}), Pose2D{}, r);
  EXPECT_FALSE(core.teleport(Pose2D{2.0 - 0.5 * r, 0.0, 0.0}));  // footprint through the wall
  EXPECT_FALSE(core.teleport(Pose2D{std::nan(""), 0.0, 0.0}));
  EXPECT_FALSE(core.teleport(Pose2D{0.0, 0.0, INFINITY}));
  EXPECT_DOUBLE_EQ(core.robot().true_pose().x, 0.0);
}

TEST(RandomFreePose, KeepsClearOfWallsStaysReachableAndDependsOnTheSeed) {
  // A 4 m room with a closed 1 m box in the middle: the box's inside is free but unreachable.
  const World room = parse_world_text("box 0 0 4 4\nbox 0 0 1 1\n");
  const Point2 home{-1.5, -1.5};
  std::set<std::pair<double, double>> seen;
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    const auto p = random_free_pose(room, 0.2, seed, home);
    ASSERT_TRUE(p);
    EXPECT_GE(room.clearance(p->x, p->y, 0.2), 0.2);
    EXPECT_LE(std::abs(p->x), 2.0 - 0.2 + 1e-9);
    EXPECT_LE(std::abs(p->y), 2.0 - 0.2 + 1e-9);
    EXPECT_FALSE(std::abs(p->x) < 0.5 && std::abs(p->y) < 0.5) << "inside the closed box: " << p->x << ", " << p->y;
    const auto again = random_free_pose(room, 0.2, seed, home);
    EXPECT_EQ(again->x, p->x);  // the same seed, the same pose
    EXPECT_EQ(again->theta, p->theta);
    seen.insert({p->x, p->y});
  }
  EXPECT_GT(seen.size(), 150u);
  EXPECT_FALSE(random_free_pose(room, 0.2, 1, Point2{1.95, 0.0}));  // no room at the start
  // Started inside the box, it stays inside.
  const auto inside = random_free_pose(room, 0.2, 3, Point2{0.0, 0.0});
  ASSERT_TRUE(inside);
  EXPECT_TRUE(std::abs(inside->x) < 0.5 && std::abs(inside->y) < 0.5);
}
