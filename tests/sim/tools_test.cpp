// The simulator's command-line tools on good and bad input (processes).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/lcm_log.hpp"
#include "common/map_file.hpp"
#include "support/process_helpers.hpp"

using botlab::testing::ChildProcess;

using botlab::testing::read_text_file;

TEST(SimTools, OfflineRunAndBadWorlds) {
  const std::string bin = BOTLAB_BIN_DIR;
  const auto dir = std::filesystem::temp_directory_path() / ("botlab_tools_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string world = (dir / "room.world").string();
  std::ofstream(world) << "# a room with a post\nbox 0.5 0 3 2\nbox 1.2 0.6 0.2 0.2 30\n";
  const std::string log = (dir / "run.lcm").string();
  ChildProcess ok({bin + "/sim_offline", "--out", log, "--path", "square", "--side", "0.5", "--sim.world", world});
  ASSERT_EQ(ok.wait_exit(60.0), 0);
  bool truncated = true;
  const auto events = botlab::read_log(log, &truncated);
  EXPECT_FALSE(truncated);
  EXPECT_GT(events.size(), 1000u);
  const botlab::OccupancyGrid truth = botlab::load_map_file((dir / "run.map").string());
  EXPECT_GT(truth.num_cells(), 1000);
  EXPECT_TRUE(std::filesystem::exists(dir / "run.png"));

  const std::string bad = (dir / "bad.world").string();
  std::ofstream(bad) << "box 0 0 3 3\nwal 1 2 3 4\n";
  const std::string out = (dir / "bad.out").string();
  ChildProcess refused({bin + "/sim_offline", "--out", (dir / "x.lcm").string(), "--sim.world", bad}, out);
  EXPECT_EQ(refused.wait_exit(30.0), 1);
  EXPECT_NE(read_text_file(out).find("bad.world:2: unknown statement 'wal'"), std::string::npos) << read_text_file(out);

  const std::string bad_map = (dir / "bad.map").string();
  std::ofstream(bad_map) << "-1 -1 3 3 0.05\n0 0 0\n0 500 0\n0 0 0\n";
  const std::string out2 = (dir / "bad_map.out").string();
  ChildProcess refused_map({bin + "/sim_world_tool", "--world", bad_map, "--out", (dir / "y").string()}, out2);
  EXPECT_EQ(refused_map.wait_exit(30.0), 1);
  EXPECT_NE(read_text_file(out2).find("bad.map"), std::string::npos) << read_text_file(out2);
  std::filesystem::remove_all(dir);
}
