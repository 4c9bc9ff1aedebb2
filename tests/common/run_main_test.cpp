// run_main: one exit status per kind of failure, whatever the program.
#include "common/run_main.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "common/cli.hpp"
#include "common/params.hpp"

namespace botlab {
namespace {

struct Knobs {
  double gain = 1.0;
  template <class V>
  void visit(V& v) {
    v("gain", gain, "a gain");
  }
};

TEST(RunMain, TheBodysStatusIsTheProgramsAndAnExceptionIsOne) {
  EXPECT_EQ(run_main("prog", [] { return 0; }), 0);
  EXPECT_EQ(run_main("prog", [] { return 7; }), 7);
  EXPECT_EQ(run_main("prog", []() -> int { throw std::runtime_error("disk on fire"); }), 1);
  EXPECT_EQ(run_main("prog", []() -> int { throw 42; }), 1);
}

TEST(RunMain, HelpAndUsageErrorsDoNotRunTheBody) {
  bool ran = false;
  const auto body = [&] {
    ran = true;
    return 0;
  };
  {
    cli::App app{"test"};
    const char* argv[] = {"prog", "--help"};
    EXPECT_EQ(run_main(app, 2, argv, "prog", body), 0);
  }
  {
    cli::App app{"test"};
    const char* argv[] = {"prog", "--no-such-flag"};
    EXPECT_NE(run_main(app, 2, argv, "prog", body), 0);
  }
  EXPECT_FALSE(ran);
}

TEST(RunMain, ABadConfigurationIsTwoAndAGoodOneReachesTheBody) {
  const auto path = std::filesystem::temp_directory_path() / "botlab_run_main_test.yaml";
  std::ofstream(path) << "knobs:\n  gain: [\n";
  Knobs knobs;
  bool ran = false;
  const auto body = [&] {
    ran = true;
    return 0;
  };
  {
    cli::App app{"test"};
    params::Binder binder(app);
    binder.bind("knobs", knobs);
    const std::string p = path.string();
    const char* argv[] = {"prog", "--config", p.c_str()};
    EXPECT_EQ(run_main(app, 3, argv, "prog", body, &binder), 2);
    EXPECT_FALSE(ran);
  }
  {
    cli::App app{"test"};
    params::Binder binder(app);
    binder.bind("knobs", knobs);
    const char* argv[] = {"prog", "--gain", "2.5"};
    EXPECT_EQ(run_main(app, 3, argv, "prog", body, &binder), 0);
    EXPECT_TRUE(ran);
    EXPECT_DOUBLE_EQ(knobs.gain, 2.5);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace botlab
