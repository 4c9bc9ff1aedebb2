#include <gtest/gtest.h>

#include <cmath>

#include "firmware/control/wheel_controller.hpp"

using namespace botlab::firmware;

namespace {
WheelControllerConfig table4_left() {
  WheelControllerConfig c;
  c.gains = PidGains{0.11, 0.10, 0.001, 0.25};
  c.pwm_slew_per_tick = 0.05;
  c.speed_filter_hz = 25.0;
  return c;
}
}  // namespace

TEST(WheelController, DutyChangesAtMostPointZeroFivePerTick) {
  WheelController wc(kLeft, table4_left());
  const auto cal = table2_calibration();
  double prev = 0.0;
  for (int i = 0; i < 40; ++i) {
    const double d = wc.update(12.0, 0.0, cal, 1.0 / 220.0);
    EXPECT_LE(std::abs(d - prev), 0.05 + 1e-12);
    prev = d;
  }
  EXPECT_GT(prev, 0.9);
  for (int i = 0; i < 5; ++i) {
    const double d = wc.update(-12.0, 0.0, cal, 1.0 / 220.0);
    EXPECT_LE(std::abs(d - prev), 0.05 + 1e-12);
    prev = d;
  }
}

TEST(WheelController, FeedForwardPlusClampedFeedback) {
  auto cfg = table4_left();
  cfg.pwm_slew_per_tick = 0.0;  // no cap, to see the terms
  WheelController wc(kLeft, cfg);
  const auto cal = table2_calibration();
  wc.update(5.0, 5.0, cal, 1.0 / 220.0);
  EXPECT_NEAR(wc.last_feedforward(), 0.071 * 5.0 + 0.065, 1e-6);
  EXPECT_NEAR(wc.last_feedback(), 0.0, 1e-3);
  wc.update(5.0, -50.0, cal, 1.0 / 220.0);  // huge error: feedback clamped at 0.25
  EXPECT_NEAR(std::abs(wc.last_feedback()), 0.25, 1e-12);
}

TEST(WheelController, ZeroSetpointMeansZeroDutyAfterRamp) {
  WheelController wc(kRight, table4_left());
  const auto cal = table2_calibration();
  for (int i = 0; i < 20; ++i) wc.update(8.0, 8.0, cal, 1.0 / 220.0);
  double d = 1.0;
  for (int i = 0; i < 30; ++i) d = wc.update(0.0, 8.0, cal, 1.0 / 220.0);
  EXPECT_EQ(d, 0.0);
}

TEST(LowPass, ConvergesWithTheCutOffTimeConstant) {
  LowPass lp(10.0);
  lp.update(0.0, 0.001);
  const double rc = 1.0 / (2.0 * M_PI * 10.0);
  double y = 0.0;
  const int n = static_cast<int>(rc / 0.0001);
  for (int i = 0; i < n; ++i) y = lp.update(1.0, 0.0001);
  EXPECT_NEAR(y, 1.0 - std::exp(-1.0), 0.01);
  EXPECT_EQ(lp.update(std::nan(""), 0.001), y);
}
