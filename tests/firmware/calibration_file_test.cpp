#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "firmware/host/calibration_file.hpp"

using namespace botlab::firmware;

namespace {
std::string tmp(const char* name) { return "/tmp/botlab_fw_" + std::to_string(::getpid()) + "_" + name; }
}  // namespace

TEST(CalibrationFile, YamlAndBinaryRoundTrip) {
  CalibrationRecord r = table2_calibration();
  r.motor_polarity[1] = -1;
  r.slope_neg[0] = 0.0712345f;
  const std::string y = tmp("cal.yaml"), b = tmp("cal.bin");
  save_calibration_yaml(y, r);
  save_calibration_binary(b, r);
  EXPECT_EQ(load_calibration(y), r);
  EXPECT_EQ(load_calibration(b), r);
  std::ifstream f(b, std::ios::binary | std::ios::ate);
  EXPECT_EQ(static_cast<int>(f.tellg()), 72);
  ::unlink(y.c_str());
  ::unlink(b.c_str());
}

TEST(CalibrationFile, BadFilesGiveErrorsNamingTheProblem) {
  auto expect_error = [](const std::string& text, const std::string& fragment) {
    try {
      calibration_from_yaml(text, "cal.yaml");
      ADD_FAILURE() << "no error for: " << text;
    } catch (const CalibrationFileError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  const std::string good = calibration_to_yaml(table2_calibration());
  expect_error("[1, 2", "not valid YAML");
  expect_error("42", "expected a YAML map");
  expect_error(good + "bogus: 1\n", "unknown key 'bogus'");
  std::string missing = good.substr(0, good.find("\nitrcpt_neg") + 1);
  expect_error(missing, "missing key 'itrcpt_neg'");
  std::string bad = good;
  bad.replace(bad.find("motor_polarity: [1"), 18, "motor_polarity: [x");
  expect_error(bad, "motor_polarity[0] is not an integer");
  expect_error("motor_polarity: [1, 1]\n", "must be a list of 3");

  const std::string path = tmp("short.bin");
  {
    std::ofstream f(path, std::ios::binary);
    const char bytes[10] = {0, 1, 2};
    f.write(bytes, sizeof bytes);
  }
  EXPECT_THROW(load_calibration(path), CalibrationFileError);
  ::unlink(path.c_str());
  EXPECT_THROW(load_calibration("/nonexistent/cal.yaml"), CalibrationFileError);
}
