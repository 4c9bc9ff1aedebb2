// The "Done when" figures on the simulator's shipped logs and on the real CARMEN data,
// measured end to end through mbot_slam --replay and slam_eval. Integration label.
#include <gtest/gtest.h>

#include <filesystem>

#include "run_helpers.hpp"

namespace botlab::slam::testing {
namespace {

const std::string kLogs = kRepo + "/logs/";

nlohmann::json replay_and_eval(const std::string& name, const std::string& log, const std::string& slam_args,
                               const std::string& eval_args = "--align none") {
  const std::string out = temp_dir(name);
  const CommandResult r = run_command(kBin + "/mbot_slam --replay " + log + " --output-dir " + out + " --quiet " + slam_args);
  EXPECT_EQ(r.status, 0) << r.output;
  const CommandResult e = run_command(kBin + "/slam_eval --estimate " + out + "/trajectory.tum --output-dir " + out + " " + eval_args);
  EXPECT_EQ(e.status, 0) << e.output;
  std::cout << name << ":\n" << e.output;
  nlohmann::json j = read_json(out + "/eval.json");
  j["report"] = read_json(out + "/report.json");
  j["dir"] = out;
  return j;
}

TEST(DriveMaze, MappingOnlyWithTruePoses) {
  const auto j = replay_and_eval("mapping", kLogs + "drive_maze.log", "--mapping-only --pose-channel TRUE_POSE",
                                 "--map " + temp_dir("mapping") + "/map.map --truth-map " + kLogs + "drive_maze.map");
  EXPECT_GE(j["map_quality"]["precision"].get<double>(), 0.9);
  EXPECT_GE(j["map_quality"]["recall"].get<double>(), 0.9);
  EXPECT_TRUE(std::filesystem::exists(j["dir"].get<std::string>() + "/map.png"));
  EXPECT_TRUE(std::filesystem::exists(j["dir"].get<std::string>() + "/fig4_map.png"));
}

TEST(DriveMaze, LocalizationOnlyOnTheTrueMap) {
  const auto j = replay_and_eval("localization", kLogs + "drive_maze.log",
                                 "--localization-only --map " + kLogs + "drive_maze.map --initial-pose-from-truth",
                                 "--align none --log " + kLogs + "drive_maze.log");
  EXPECT_LE(j["pose_error"]["translation_m"]["rms"].get<double>(), 0.02);
  EXPECT_LE(j["pose_error"]["rotation_deg"]["rms"].get<double>(), 1.0);
  EXPECT_GT(j["pose_error"]["translation_m"]["count"].get<int>(), 200);
}

TEST(DriveMaze, FullSlam500Particles) {
  const auto j = replay_and_eval("full", kLogs + "drive_maze.log", "--num-particles 500 --initial-pose-from-truth --particles-every 20",
                                 "--align none --log " + kLogs + "drive_maze.log --map " + temp_dir("full") +
                                     "/map.map --particles " + temp_dir("full") + "/particles.txt");
  EXPECT_LE(j["pose_error"]["translation_m"]["rms"].get<double>(), 0.03);
  EXPECT_LE(j["pose_error"]["rotation_deg"]["rms"].get<double>(), 1.5);
  for (const char* png : {"fig4_map.png", "fig5_particles.png", "fig6_estimate_vs_truth.png", "error_translation.png"}) {
    EXPECT_TRUE(std::filesystem::exists(j["dir"].get<std::string>() + "/" + png)) << png;
  }
}

TEST(DriveMaze, FullSlam500ParticlesFullRaysAtDefaults) {
  // Every lidar sample kept (four times the rays): the defaults serve it (a scan updates a cell
  // once, so evidence does not grow with the ray density).
  const auto j = replay_and_eval("full_rays", kLogs + "drive_maze_full_rays.log", "--num-particles 500 --initial-pose-from-truth",
                                 "--align none --log " + kLogs + "drive_maze_full_rays.log");
  EXPECT_LE(j["pose_error"]["translation_m"]["rms"].get<double>(), 0.03);
  EXPECT_LE(j["pose_error"]["rotation_deg"]["rms"].get<double>(), 1.5);
}

TEST(DriveMaze, RelocalizationFrom20SeededStarts) {
  int good = 0;
  for (int k = 1; k <= 20; ++k) {
    const double skip = static_cast<int>(k * 73 % 300) / 10.0;  // start at different places of the circuit
    const std::string out = temp_dir("reloc" + std::to_string(k));
    const CommandResult r = run_command(kBin + "/mbot_slam --replay " + kLogs + "drive_maze.log --localization-only --map " + kLogs +
                            "drive_maze.map --random-initial-pos --quiet --output-dir " + out + " --skip-seconds " +
                            std::to_string(skip) + " --filter.seed " + std::to_string(k));
    ASSERT_EQ(r.status, 0) << r.output;
    const auto rel = read_json(out + "/report.json")["relocalization"];
    const bool ok = rel["converged"].get<bool>() && rel["error_m"].get<double>() <= 0.05 &&
                    rel["error_deg"].get<double>() <= 3.0 && rel["seconds_of_log"].get<double>() <= 10.0;
    std::cout << "seed " << k << " skip " << skip << " s: " << rel.dump() << "\n";
    good += ok;
    std::filesystem::remove_all(out);
  }
  std::cout << "relocalization: " << good << "/20 within 5 cm, 3 deg, 10 s of log\n";
  EXPECT_GE(good, 18);
}

TEST(Replay, IsDeterministic) {
  const std::string a = temp_dir("det_a"), b = temp_dir("det_b");
  for (const auto& out : {a, b}) {
    ASSERT_EQ(run_command(kBin + "/mbot_slam --replay " + kLogs + "drive_maze_full_rays.log --quiet --num-particles 300 --output-dir " + out).status, 0);
  }
  EXPECT_EQ(read_file(a + "/trajectory.tum"), read_file(b + "/trajectory.tum"));
  EXPECT_EQ(read_file(a + "/map.map"), read_file(b + "/map.map"));
  EXPECT_FALSE(read_file(a + "/trajectory.tum").empty());
  const auto rep = read_json(a + "/report.json");
  EXPECT_GT(rep["updates"].get<int>(), 100);
  EXPECT_GT(rep["speed_vs_real_time"].get<double>(), 0.0);
}

TEST(RealData, IntelFullSlamRelationError) {
  const std::string lcm = temp_dir("intel.lcm");
  const std::string d = kData + "/carmen/";
  ASSERT_EQ(run_command(kBin + "/carmen2lcm " + d + "intel_gfs_rawodom_910.json.gz " + lcm + " --truth " + d + "intel_corrected_log_910.json.gz").status, 0);
  const auto j = replay_and_eval("intel", lcm, "--num-particles 500 --config " + kRepo + "/config/sensors/carmen.yaml",
                                 "--log " + lcm + " --relations " + d + "intel.relations --map " + temp_dir("intel") + "/map.map");
  EXPECT_EQ(j["relation_error"]["used"].get<int>(), 90);
  // GMapping scores 0.036 m, Kuemmerle's graph SLAM 0.031 m, raw odometry 3.31 m on these 90
  // relations; measured 0.019-0.023 m over filter seeds 1-3 (0.042 m without scan matching).
  EXPECT_LT(j["relation_error"]["translation_m"]["mean"].get<double>(), 0.03);
  EXPECT_GT(j["odometry_relation_error"]["translation_m"]["mean"].get<double>(), 1.0);
}

TEST(RealData, MitCsailFullSlam) {
  const std::string lcm = temp_dir("csail.lcm");
  const std::string d = kData + "/carmen/";
  ASSERT_EQ(run_command(kBin + "/carmen2lcm " + d + "mit-csail.clf.gz " + lcm + " --truth " + d + "csail.corrected.log.gz").status, 0);
  const auto j = replay_and_eval("csail", lcm, "--num-particles 500 --config " + kRepo + "/config/sensors/carmen.yaml",
                                 "--log " + lcm + " --map " + temp_dir("csail") + "/map.map");
  // Measured 0.071-0.096 m over filter seeds 1-3 (0.27 m without scan matching; odometry 8.7 m).
  EXPECT_LT(j["pose_error"]["translation_m"]["rms"].get<double>(), 0.25);
  EXPECT_LT(j["pose_error"]["translation_m"]["rms"].get<double>(), j["odometry_pose_error"]["translation_m"]["rms"].get<double>() / 20);
}

// The corrected Intel log with odometry that drifts (5 % translation noise, 2 % scale bias,
// 2.5 deg/m heading noise, 0.25 deg/m bias): SLAM must take out the drift, not follow it.
TEST(RealData, IntelWithDriftingOdometry) {
  const std::string lcm = temp_dir("intel_drift.lcm");
  const std::string d = kData + "/carmen/";
  ASSERT_EQ(run_command(kBin + "/carmen_drift " + d + "intel-corrected.log.gz " + lcm + " --seed 2").status, 0);
  const auto j = replay_and_eval("intel_drift", lcm, "--num-particles 500 --config " + kRepo + "/config/sensors/carmen.yaml",
                                 "--align ls --log " + lcm);
  // Measured 0.059-0.183 m over noise seeds 1-3 x filter seeds 1-3 (odometry 4-12 m; 0.38 m for
  // noise seed 1 of the earlier, std:: noise without scan matching).
  EXPECT_LT(j["pose_error"]["translation_m"]["rms"].get<double>(), 0.25);
  EXPECT_LT(j["pose_error"]["rotation_deg"]["rms"].get<double>(), 2.0);
  EXPECT_GT(j["odometry_pose_error"]["translation_m"]["rms"].get<double>(), 2.0);
}

}  // namespace
}  // namespace botlab::slam::testing
