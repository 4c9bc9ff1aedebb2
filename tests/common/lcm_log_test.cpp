#include <gtest/gtest.h>

#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <filesystem>
#include <fstream>

#include "common/lcm_log.hpp"

using namespace botlab;

namespace {
std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("botlab_log_" + name + ".lcm")).string();
}

void write_poses(const std::string& path, int n) {
  LogWriter writer(path);
  for (int i = 0; i < n; ++i) {
    mbot_lcm_msgs::pose2D_t p;
    p.utime = 1000 * i;
    p.x = static_cast<float>(i);
    p.y = 0;
    p.theta = 0;
    writer.write_message(p.utime, "SLAM_POSE", p);
  }
  EXPECT_EQ(writer.events_written(), n);
}
}  // namespace

TEST(LcmLog, WritesAndReadsBack) {
  const auto path = temp_path("roundtrip");
  write_poses(path, 10);
  LogReader reader(path);
  int n = 0;
  while (auto ev = reader.next()) {
    EXPECT_EQ(ev->channel, "SLAM_POSE");
    EXPECT_EQ(ev->timestamp, 1000 * n);
    auto pose = ev->decode<mbot_lcm_msgs::pose2D_t>();
    ASSERT_TRUE(pose.has_value());
    EXPECT_FLOAT_EQ(pose->x, static_cast<float>(n));
    ++n;
  }
  EXPECT_EQ(n, 10);
  EXPECT_FALSE(reader.truncated());
  EXPECT_EQ(reader.position(), reader.file_size());
}

TEST(LcmLog, MissingFileIsAClearError) {
  try {
    LogReader reader("/nonexistent/botlab.lcm");
    FAIL() << "no error";
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/botlab.lcm"), std::string::npos);
  }
  EXPECT_THROW(LogWriter("/nonexistent/dir/out.lcm"), LogError);
}

TEST(LcmLog, TruncatedLogKeepsCompleteEventsAndReportsTheTail) {
  const auto path = temp_path("truncated");
  write_poses(path, 10);
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size - 7);  // cut into the last event
  bool truncated = false;
  const auto events = read_log(path, &truncated);
  EXPECT_EQ(events.size(), 9u);
  EXPECT_TRUE(truncated);
}

TEST(LcmLog, GarbageFileYieldsNoEventsAndNoCrash) {
  const auto path = temp_path("garbage");
  {
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < 4096; ++i) out.put(static_cast<char>((i * 7919) & 0xff));
  }
  bool truncated = false;
  const auto events = read_log(path, &truncated);
  EXPECT_TRUE(events.empty());
  EXPECT_TRUE(truncated);
}

TEST(LcmLog, DecodeOfTheWrongTypeIsNullopt) {
  LogEvent ev;
  ev.data = {1, 2, 3};
  EXPECT_FALSE(ev.decode<mbot_lcm_msgs::pose2D_t>().has_value());
}
