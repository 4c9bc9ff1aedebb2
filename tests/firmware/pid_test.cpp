#include <gtest/gtest.h>

#include <cmath>

#include "firmware/control/pid.hpp"

using namespace botlab::firmware;

TEST(Pid, ProportionalIntegralAndClampedOutput) {
  Pid pid(PidGains{0.5, 1.0, 0.0, 0.3});
  EXPECT_NEAR(pid.update(1.0, 0.8, 0.01), 0.5 * 0.2 + 1.0 * 0.2 * 0.01, 1e-12);
  for (int i = 0; i < 1000; ++i) pid.update(10.0, 0.0, 0.01);
  EXPECT_DOUBLE_EQ(pid.last_output(), 0.3);
  EXPECT_LE(pid.integral_term(), 0.3 + 1e-12);  // no wind-up past the clamp
  pid.reset();
  EXPECT_EQ(pid.integral_term(), 0.0);
}

TEST(Pid, DerivativeActsOnMeasurementAndBadInputIsIgnored) {
  Pid pid(PidGains{0.0, 0.0, 0.1, 10.0});
  pid.update(0.0, 0.0, 0.01);
  EXPECT_NEAR(pid.update(5.0, 0.1, 0.01), -0.1 * 0.1 / 0.01, 1e-12);  // set-point step: no kick
  const double before = pid.last_output();
  EXPECT_EQ(pid.update(1.0, 0.0, 0.0), before);
  EXPECT_EQ(pid.update(std::nan(""), 0.0, 0.01), before);
}
