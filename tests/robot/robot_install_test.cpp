// `cmake --install` into a temporary prefix holds the programs, data, systemd units and udev
// rules, the units name that prefix, and `systemd-analyze verify` accepts them (when the machine
// has systemd-analyze).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Result {
  int status = -1;
  std::string output;
};

Result run(const std::string& command) {
  Result r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p) != nullptr) r.output += buf.data();
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool executable(const fs::path& p) { return access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p); }

std::string exec_binary(const std::string& unit_text) {
  const auto at = unit_text.find("\nExecStart=");
  if (at == std::string::npos) return "";
  const auto start = at + 11;
  return unit_text.substr(start, unit_text.find_first_of(" \n", start) - start);
}

class Install : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    char tmpl[] = "/tmp/botlab_install_XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    prefix_ = tmpl;
    install_ = run(std::string("\"") + BOTLAB_CMAKE_COMMAND + "\" --install \"" + BOTLAB_BUILD_DIR + "\" --prefix " +
                   prefix_.string());
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    if (!::testing::UnitTest::GetInstance()->failed_test_count()) fs::remove_all(prefix_, ec);
  }
  static fs::path prefix_;
  static Result install_;
  const std::vector<std::string> core_ = {"botlab-bridge.service", "botlab-lidar.service", "botlab-slam.service",
                                          "botlab-planner.service", "botlab-controller.service",
                                          "botlab-exploration.service", "botlab-multicast.service"};
  const std::vector<std::string> optional_ = {"botlab-vision.service", "botlab-viewer.service"};
  fs::path units() const { return prefix_ / "lib/systemd/system"; }
};
fs::path Install::prefix_;
Result Install::install_;

}  // namespace

TEST_F(Install, Succeeds) { ASSERT_EQ(install_.status, 0) << install_.output; }

TEST_F(Install, ProgramsAndData) {
  for (const char* program : {"mbot_lcm_serial", "rplidar_driver", "mbot_slam", "motion_planning_server",
                              "mbot_motion_controller", "exploration", "mbot_sim", "mbot_calibrate", "slam_eval",
                              "mbot_vision"}) {
    EXPECT_TRUE(executable(prefix_ / "bin" / program)) << program;
  }
  EXPECT_TRUE(fs::exists(prefix_ / "share/botlab/config/botlab.yaml"));
  EXPECT_TRUE(fs::exists(prefix_ / "share/botlab/urdf/mbot_classic.urdf"));
  EXPECT_TRUE(fs::exists(prefix_ / "share/botlab/lcmtypes/lidar_t.lcm"));
  EXPECT_TRUE(fs::exists(prefix_ / "share/botlab/botlab.default"));
  EXPECT_TRUE(fs::exists(prefix_ / "share/botlab/models/detector.onnx"));  // the vision unit's BOTLAB_DETECTOR_MODEL
  EXPECT_FALSE(fs::exists(prefix_ / "bin/rplidar_codec_test"));  // tests are not installed
}

TEST_F(Install, InstalledProgramReadsTheInstalledFiles) {
  const std::string share = (prefix_ / "share/botlab").string();
  const Result r = run("BOTLAB_URDF=" + share + "/urdf/mbot_classic.urdf " + (prefix_ / "bin/rplidar_driver").string() +
                       " --config " + share + "/config/botlab.yaml --dump-config");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("keep_every"), std::string::npos) << r.output;
}

TEST_F(Install, UnitsNameThePrefixAndTheTargetHoldsTheStack) {
  for (const auto& u : core_) {
    SCOPED_TRACE(u);
    ASSERT_TRUE(fs::exists(units() / u));
    const std::string text = slurp(units() / u);
    EXPECT_EQ(text.find('@'), std::string::npos) << "unsubstituted template variable";
    if (u != "botlab-multicast.service") {
      EXPECT_NE(text.find("Restart="), std::string::npos);  // the oneshot has none
    }
    EXPECT_NE(text.find("PartOf=botlab.target"), std::string::npos);
    const std::string exe = exec_binary(text);
    if (u != "botlab-multicast.service") {
      EXPECT_EQ(exe.rfind((prefix_ / "bin").string(), 0), 0u) << exe;
      EXPECT_TRUE(executable(exe)) << exe;
      EXPECT_NE(text.find("BOTLAB_URDF=" + (prefix_ / "share/botlab/urdf/mbot_classic.urdf").string()), std::string::npos);
    }
  }
  for (const auto& u : optional_) {
    const std::string text = slurp(units() / u);
    EXPECT_NE(text.find("ConditionFileIsExecutable=" + exec_binary(text)), std::string::npos) << u;
  }
  std::string target;  // without the comments
  {
    std::istringstream in(slurp(units() / "botlab.target"));
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line[0] != '#') target += line + "\n";
    }
  }
  for (const char* u : {"botlab-bridge.service", "botlab-lidar.service", "botlab-slam.service", "botlab-planner.service",
                        "botlab-controller.service", "botlab-vision.service", "botlab-viewer.service"}) {
    EXPECT_NE(target.find(u), std::string::npos) << u;
  }
  EXPECT_EQ(target.find("botlab-exploration"), std::string::npos) << "exploration is started by hand, not on boot";
  EXPECT_NE(target.find("WantedBy=multi-user.target"), std::string::npos);
  EXPECT_NE(slurp(units() / "botlab-slam.service").find("After=botlab-multicast.service botlab-bridge.service botlab-lidar.service"),
            std::string::npos);
}

TEST_F(Install, UdevRulesGiveTheMbotNamesWithoutClashing) {
  const fs::path rules = prefix_ / "lib/udev/rules.d/70-botlab-mbot.rules";
  ASSERT_TRUE(fs::exists(rules));
  EXPECT_FALSE(fs::exists(prefix_ / "lib/udev/rules.d/50-mbot.rules"));  // the MBot's own file name
  const std::string text = slurp(rules);
  for (const char* name : {"SYMLINK+=\"mbot_lcm\"", "SYMLINK+=\"mbot_tty\"", "SYMLINK+=\"rplidar\"", "SYMLINK+=\"mbot_bootldr\""}) {
    EXPECT_NE(text.find(name), std::string::npos) << name;
  }
  for (const char* id : {"\"2e8a\"", "\"000b\"", "\"0003\"", "\"10c4\"", "\"ea60\"", "ID_USB_INTERFACE_NUM}==\"02\""}) {
    EXPECT_NE(text.find(id), std::string::npos) << id;
  }
  EXPECT_EQ(text.find("NAME="), std::string::npos) << "renaming a node would clash with other rules";
  EXPECT_EQ(text.find("SYMLINK=\""), std::string::npos) << "SYMLINK= would drop other rules' links; use SYMLINK+=";
}

TEST_F(Install, SystemdAnalyzeVerifiesTheUnits) {
  if (run("command -v systemd-analyze").status != 0) GTEST_SKIP() << "systemd-analyze not installed";
  std::string files, optional_missing;
  const auto add = [](std::string& list, const fs::path& p) {
    list += ' ';
    list += p.string();
  };
  for (const auto& u : core_) add(files, units() / u);
  add(files, units() / "botlab.target");
  for (const auto& u : optional_) add(executable(exec_binary(slurp(units() / u))) ? files : optional_missing, units() / u);
  const Result r = run("SYSTEMD_LOG_LEVEL=warning systemd-analyze verify --man=no" + files);
  EXPECT_EQ(r.status, 0) << r.output;
  // What systemd-analyze says about units it cannot find in the temporary prefix's search path is
  // not about our units; anything naming one of our files is.
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("botlab") != std::string::npos) ADD_FAILURE() << line;
  }
  // A unit whose program is not installed yet (vision, viewer) fails verify only for that reason.
  if (!optional_missing.empty()) {
    const Result o = run("SYSTEMD_LOG_LEVEL=warning systemd-analyze verify --man=no" + optional_missing);
    std::istringstream ol(o.output);
    for (std::string line; std::getline(ol, line);) {
      if (line.find("botlab") != std::string::npos && line.find("is not executable") == std::string::npos &&
          line.find("No such file") == std::string::npos) {
        ADD_FAILURE() << line;
      }
    }
  }
}
