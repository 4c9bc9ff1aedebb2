// The command-line facade (common/cli.hpp): values, flags, checks and exit codes as CLI11's.
#include "common/cli.hpp"

#include <gtest/gtest.h>

namespace botlab::cli {
namespace {

TEST(Cli, OptionsAndFlagsTakeTheirValues) {
  App app{"test"};
  int loops = 4;
  double side = 1.0;
  std::string name;
  std::vector<std::string> files;
  bool quiet = false;
  app.add_option("--loops", loops, "loops");
  app.add_option("--side", side, "side");
  app.add_option("--name", name, "name");
  app.add_option("--file", files, "files");
  app.add_flag("-q,--quiet", quiet, "quiet");
  ASSERT_FALSE(app.parse({"--loops", "7", "--side", "0.5", "--name", "x", "--file", "a", "--file", "b", "-q"}));
  EXPECT_EQ(loops, 7);
  EXPECT_DOUBLE_EQ(side, 0.5);
  EXPECT_EQ(name, "x");
  EXPECT_EQ(files, (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(quiet);
}

TEST(Cli, DefaultsStayWhenAnOptionIsNotGiven) {
  App app{"test"};
  int loops = 4;
  auto* option = app.add_option("--loops", loops, "loops");
  ASSERT_FALSE(app.parse(std::vector<std::string>{}));
  EXPECT_EQ(loops, 4);
  EXPECT_EQ(option->count(), 0u);
}

TEST(Cli, ChecksRejectBadValuesWithANonZeroExitCode) {
  {
    App app{"test"};
    int loops = 4;
    app.add_option("--loops", loops, "loops")->check(Range(1, 10));
    auto code = app.parse({"--loops", "11"});
    ASSERT_TRUE(code);
    EXPECT_NE(*code, 0);
  }
  {
    App app{"test"};
    double d = 1.0;
    app.add_option("--d", d, "d")->check(PositiveNumber);
    EXPECT_NE(app.parse({"--d", "0"}).value_or(0), 0);
  }
  {
    App app{"test"};
    double d = 1.0;
    app.add_option("--d", d, "d")->check(NonNegativeNumber);
    EXPECT_FALSE(app.parse({"--d", "0"}));
    EXPECT_NE(app.parse({"--d", "-1"}).value_or(0), 0);
  }
  {
    App app{"test"};
    std::string task;
    app.add_option("--task", task, "task")->check(IsMember({"speed-run", "maze-explorer"}));
    EXPECT_NE(app.parse({"--task", "sprint"}).value_or(0), 0);
  }
  {
    App app{"test"};
    std::string file;
    app.add_option("--file", file, "file")->check(ExistingFile);
    EXPECT_NE(app.parse({"--file", "/nonexistent/botlab"}).value_or(0), 0);
  }
}

TEST(Cli, MissingRequiredOptionsAndExclusiveFlagsAreErrors) {
  {
    App app{"test"};
    std::string map;
    app.add_option("--map", map, "map")->required();
    EXPECT_NE(app.parse(std::vector<std::string>{}).value_or(0), 0);
  }
  {
    App app{"test"};
    bool a = false, b = false;
    auto* fa = app.add_flag("--a", a, "a");
    auto* fb = app.add_flag("--b", b, "b");
    fa->excludes(fb);
    EXPECT_NE(app.parse({"--a", "--b"}).value_or(0), 0);
    EXPECT_FALSE(app.parse({"--a"}));
  }
}

TEST(Cli, HelpExitsWithZero) {
  App app{"test"};
  int loops = 4;
  app.add_option("--loops", loops, "loops");
  testing::internal::CaptureStdout();
  auto code = app.parse({"--help"});
  const std::string help = testing::internal::GetCapturedStdout();
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 0);
  EXPECT_NE(help.find("--loops"), std::string::npos) << help;
}

TEST(Cli, UnknownOptionsAreErrors) {
  App app{"test"};
  EXPECT_NE(app.parse({"--frobnicate"}).value_or(0), 0);
}

}  // namespace
}  // namespace botlab::cli
