#include <gtest/gtest.h>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/channels.hpp"
#include "common/lcm_log.hpp"
#include "logtools/carmen.hpp"
#include "logtools/log_stats.hpp"

namespace botlab::logtools {
namespace {

const std::string kCarmen = std::string(BOTLAB_DATA_DIR) + "/carmen/";

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("botlab_logtools_" + name)).string();
}

TEST(Carmen, ParsesFlaserAndOdomAndCountsMalformed) {
  const std::string text =
      "# comment\n"
      "PARAM robot_frontlaser_offset 0.0 nohost 0\n"
      "FLASER 3 1.0 2.0 3.0 0.1 0.2 0.3 1.1 1.2 1.3 100.5 host 0.5\n"
      "FLASER 3 1.0 2.0 0.1 0.2 0.3 1.1 1.2 1.3 100.6 host 0.6\n"    // one range short
      "FLASER 3 1.0 abc 3.0 0.1 0.2 0.3 1.1 1.2 1.3 100.7 host 0.7\n"  // not a number
      "FLASER 3 1.0 nan 3.0 0.1 0.2 0.3 1.1 1.2 1.3 100.8 host 0.8\n"  // NaN
      "FLASER -2 host\n"
      "ODOM 1 2 3 0 0 0 101.0 host 1.0\n"
      "ODOM 1 2\n"
      "garbage line\n"
      "\n";
  const CarmenLog log = parse_carmen(text);
  ASSERT_EQ(log.scans.size(), 1u);
  EXPECT_EQ(log.scans[0].utime, 100'500'000);
  EXPECT_FLOAT_EQ(log.scans[0].ranges[2], 3.0f);
  EXPECT_DOUBLE_EQ(log.scans[0].pose.x, 0.1);
  EXPECT_DOUBLE_EQ(log.scans[0].odometry.y, 1.2);
  ASSERT_EQ(log.odometry.size(), 1u);
  EXPECT_EQ(log.comments, 1);
  EXPECT_EQ(log.other_messages, 1);
  EXPECT_EQ(log.malformed_total(), 6);
}

TEST(Carmen, BeamAnglesAreCounterClockwiseFromMinus90) {
  const auto a = beam_angles(361);
  EXPECT_NEAR(a.front(), -M_PI / 2, 1e-6);
  EXPECT_NEAR(a.back(), M_PI / 2, 1e-6);
  EXPECT_NEAR(a[1] - a[0], M_PI / 360, 1e-6);
  const auto b = beam_angles(180);
  EXPECT_NEAR(b.front(), -M_PI / 2, 1e-6);
  EXPECT_NEAR(b[1] - b[0], M_PI / 180, 1e-6);
  for (size_t i = 1; i < b.size(); ++i) EXPECT_GT(b[i], b[i - 1]);
}

TEST(Carmen, JsonSubsetAndBadJson) {
  const auto log = parse_intel_json(
      R"({"map": {"10.5": {"x": 1, "y": 2, "theta": 0.5, "range": [1.0, 2.0]}, "9.0": {"x": 0, "y": 0, "theta": 0, "range": [1.0]},
                  "bad": {"x": 1, "y": 2, "theta": 0.5, "range": [1.0]}, "11": {"x": 1, "range": [1.0]}}})");
  ASSERT_EQ(log.scans.size(), 2u);
  EXPECT_EQ(log.scans[0].utime, 9'000'000);  // sorted by time
  EXPECT_EQ(log.malformed_total(), 2);
  EXPECT_THROW(parse_intel_json("{not json"), std::runtime_error);
  EXPECT_THROW(parse_intel_json(R"({"other": 1})"), std::runtime_error);
}

TEST(Carmen, ConvertsEveryDatasetFile) {
  for (const char* name : {"mit-csail.clf.gz", "csail.corrected.log.gz", "intel-corrected.log.gz", "intel_gfs_rawodom_910.json.gz",
                           "intel_corrected_log_910.json.gz"}) {
    const CarmenLog log = read_carmen_file(kCarmen + name);
    EXPECT_GT(log.scans.size(), 400u) << name;
    EXPECT_EQ(log.malformed_total(), 0) << name;
    const std::string out = temp_path(std::string(name) + ".lcm");
    const auto stats = write_lcm_log(log, nullptr, out, false);
    EXPECT_EQ(stats.lidar, static_cast<int64_t>(log.scans.size()));
    const LogStats s = scan_log(out);
    EXPECT_EQ(s.channels.at(channels::kLidar).messages, stats.lidar) << name;
    EXPECT_FALSE(s.truncated);
    std::filesystem::remove(out);
  }
  // intel.relations is not a laser log: every line is skipped and counted.
  const CarmenLog rel = read_carmen_file(kCarmen + "intel.relations");
  EXPECT_TRUE(rel.scans.empty());
  EXPECT_GT(rel.malformed_total(), 2000);
}

TEST(Carmen, TruthMatchesByTimeAndByRanges) {
  const CarmenLog raw = read_carmen_file(kCarmen + "mit-csail.clf.gz");
  const CarmenLog corrected = read_carmen_file(kCarmen + "csail.corrected.log.gz");
  const std::string out = temp_path("csail.lcm");
  const auto stats = write_lcm_log(raw, &corrected, out, false);
  EXPECT_EQ(stats.truth, 406);  // every corrected scan found its original by its ranges
  const auto events = read_log(out);
  int lidar = 0;
  for (const auto& ev : events) {
    if (ev.channel != channels::kLidar) continue;
    const auto m = ev.decode<mbot_lcm_msgs::lidar_t>();
    ASSERT_TRUE(m);
    EXPECT_EQ(m->num_ranges, 361);
    EXPECT_EQ(static_cast<int>(m->thetas.size()), 361);
    EXPECT_LT(m->thetas.front(), m->thetas.back());
    ++lidar;
  }
  EXPECT_EQ(lidar, 1988);
  std::filesystem::remove(out);
  const CarmenLog intel = read_carmen_file(kCarmen + "intel_gfs_rawodom_910.json.gz");
  const CarmenLog intel_truth = read_carmen_file(kCarmen + "intel_corrected_log_910.json.gz");
  EXPECT_EQ(write_lcm_log(intel, &intel_truth, out, false).truth, 910);
  std::filesystem::remove(out);
}

TEST(Carmen, MissingFileIsAClearError) {
  EXPECT_THROW(read_carmen_file("/nonexistent/file.clf"), std::runtime_error);
  EXPECT_THROW(read_carmen_file("/nonexistent/file.gz"), std::runtime_error);
  const std::string bad = temp_path("bad.gz");
  std::ofstream(bad) << "not gzip at all";
  EXPECT_THROW(read_carmen_file(bad), std::runtime_error);
  std::filesystem::remove(bad);
}

TEST(LogStats, CountsAndReportsTruncation) {
  const std::string path = temp_path("stats.lcm");
  {
    LogWriter w(path);
    mbot_lcm_msgs::pose2D_t p{};
    for (int i = 0; i < 11; ++i) w.write_message(1'000'000 + i * 100'000, channels::kOdometry, p);
    w.write_message(1'500'000, channels::kTruePose, p);
  }
  LogStats s = scan_log(path);
  EXPECT_EQ(s.channels.at(channels::kOdometry).messages, 11);
  EXPECT_NEAR(s.channels.at(channels::kOdometry).rate(), 10.0, 1e-9);
  EXPECT_NEAR(s.duration(), 1.0, 1e-9);
  EXPECT_EQ(s.out_of_order, 1);
  EXPECT_FALSE(s.truncated);
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size - 7);
  s = scan_log(path);
  EXPECT_TRUE(s.truncated);
  EXPECT_EQ(s.channels.at(channels::kOdometry).messages, 11);
  EXPECT_NE(format_stats(s).find("TRUNCATED"), std::string::npos);
  std::filesystem::remove(path);
  EXPECT_THROW(scan_log(path), LogError);
}

}  // namespace
}  // namespace botlab::logtools
