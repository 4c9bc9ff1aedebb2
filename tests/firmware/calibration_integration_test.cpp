// mbot_calibrate through the real serial path: emulated Pico on a pty + mbot_lcm_serial + LCM
// (udpm port 7704). The fitted slopes must match the plant's true ones (report Table II) within 3 %.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "firmware/host/calibration_file.hpp"
#include "firmware/plant/plant.hpp"
#include "support/process_helpers.hpp"

using namespace botlab;
using botlab::testing::ChildProcess;

namespace {
const std::string kBin = BOTLAB_BIN_DIR;
std::string tmp(const char* name) { return "/tmp/botlab_fwcal_" + std::to_string(::getpid()) + "_" + name; }
std::string pty_of(ChildProcess& emu) {
  std::string path;
  emu.wait_for(
      [&](const std::string& out, const std::string&) {
        const auto k = out.find("mbot_firmware_emu: pty ");
        const auto e = k == std::string::npos ? k : out.find('\n', k);
        if (e == std::string::npos) return false;
        path = out.substr(k + 23, e - k - 23);
        return true;
      },
      10.0);
  return path;
}
}  // namespace

TEST(CalibrationIntegration, CalibrateThroughTheBridgeRecoversThePlantSlopes) {
  const std::string lcm = "udpm://239.255.76.67:7704?ttl=0";
  ChildProcess emu(kBin + "/mbot_firmware_emu", {"--emulator.seed", "3"});
  const std::string pty = pty_of(emu);
  ASSERT_FALSE(pty.empty()) << emu.err();
  ChildProcess bridge(kBin + "/mbot_lcm_serial", {"--device", pty, "--lcm-url", lcm});
  const std::string yaml = tmp("cal.yaml"), bin = tmp("cal.bin");
  ChildProcess cal(kBin + "/mbot_calibrate", {"--lcm-url", lcm, "--output-yaml", yaml, "--output-bin", bin, "--timeout", "90"});
  const int status = cal.wait_exit(100.0);
  ASSERT_EQ(status, 0) << cal.out() << cal.err() << bridge.err();
  std::printf("%s", cal.out().c_str());
  const firmware::CalibrationRecord from_yaml = firmware::load_calibration(yaml);
  const firmware::CalibrationRecord from_bin = firmware::load_calibration(bin);
  EXPECT_EQ(from_yaml, from_bin);
  EXPECT_EQ(firmware::validate(from_bin), "");
  const plant::PlantParams truth;  // the emulator runs the default plant
  const double want[4] = {truth.left_slope_pos, truth.right_slope_pos, truth.left_slope_neg, truth.right_slope_neg};
  const double got[4] = {from_bin.slope_pos[0], from_bin.slope_pos[1], from_bin.slope_neg[0], from_bin.slope_neg[1]};
  const char* names[4] = {"left slope_pos", "right slope_pos", "left slope_neg", "right slope_neg"};
  for (int i = 0; i < 4; ++i) {
    std::printf("[ figures ] via serial: %-15s true %.4f fitted %.4f (error %+.2f%%)\n", names[i], want[i], got[i],
                100.0 * (got[i] - want[i]) / want[i]);
    EXPECT_NEAR(got[i], want[i], 0.03 * want[i]) << names[i];
  }
  std::ifstream f(bin, std::ios::binary | std::ios::ate);
  EXPECT_EQ(static_cast<int>(f.tellg()), 72);
  ::unlink(yaml.c_str());
  ::unlink(bin.c_str());
}

TEST(CalibrationIntegration, EmulatorRefusesABadCalibrationAndNamesTheValue) {
  const std::string path = tmp("bad.yaml");
  firmware::CalibrationRecord r = firmware::table2_calibration();
  r.slope_pos[1] = -0.5f;
  firmware::save_calibration_yaml(path, r);
  ChildProcess emu(kBin + "/mbot_firmware_emu", {"--calibration", path});
  EXPECT_TRUE(emu.wait_for(
      [](const std::string&, const std::string& e) {
        return e.find("refusing to drive: slope_pos[1] = -0.5: must be > 0") != std::string::npos;
      },
      10.0))
      << emu.err();
  emu.stop();
  // A malformed file is an error at start-up, not a crash.
  {
    std::ofstream f(path);
    f << "motor_polarity: [1, 1]\n";
  }
  ChildProcess bad(kBin + "/mbot_firmware_emu", {"--calibration", path});
  EXPECT_EQ(bad.wait_exit(10.0), 2);
  EXPECT_NE(bad.err().find("must be a list of 3"), std::string::npos) << bad.err();
  ::unlink(path.c_str());
}
