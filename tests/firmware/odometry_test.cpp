#include <gtest/gtest.h>

#include <cmath>

#include "firmware/control/odometry.hpp"

using namespace botlab::firmware;

TEST(Odometry, IntegratesWithTheMeasuredInterval) {
  Odometry odo(false, 0.0);
  // Uneven ticks: the pose depends on the true dt, not an assumed 1/220 s.
  const double dts[4] = {0.004, 0.006, 0.0035, 0.0065};
  double t = 0.0;
  for (int i = 0; i < 400; ++i) {
    odo.update(0.25, 0.0, 0.0, false, dts[i % 4]);
    t += dts[i % 4];
  }
  EXPECT_NEAR(odo.pose().x, 0.25 * t, 1e-9);
  EXPECT_NEAR(odo.pose().y, 0.0, 1e-12);
}

TEST(Odometry, CircleClosesWithMidpointHeading) {
  Odometry odo(false, 0.0);
  const double w = 0.5, v = 0.25, dt = 1.0 / 220.0;
  const int n = static_cast<int>(std::round(2.0 * M_PI / w / dt));
  for (int i = 0; i < n; ++i) odo.update(v, w, 0.0, false, dt);
  EXPECT_NEAR(odo.pose().x, 0.0, 2e-3);
  EXPECT_NEAR(odo.pose().y, 0.0, 2e-3);
}

TEST(Gyrodometry, TakesTheGyroOnlyWhenItDisagreesBeyondTheThreshold) {
  Odometry odo(true, 0.001);
  // Small disagreement: encoders win.
  odo.update(0.0, 0.1, 0.1 * 0.01 + 0.0005, true, 0.01);
  EXPECT_NEAR(odo.pose().theta, 0.001, 1e-12);
  EXPECT_EQ(odo.gyro_ticks(), 0);
  // Large disagreement (a slipping wheel): the gyro wins.
  odo.update(0.0, 1.0, 0.002, true, 0.01);
  EXPECT_NEAR(odo.pose().theta, 0.003, 1e-12);
  EXPECT_EQ(odo.gyro_ticks(), 1);
  // Gyro invalid: encoders.
  odo.update(0.0, 1.0, 0.5, false, 0.01);
  EXPECT_NEAR(odo.pose().theta, 0.013, 1e-12);
}

TEST(Odometry, WrapsHeadingAndIgnoresBadInput) {
  Odometry odo(false, 0.0);
  odo.reset({0, 0, 3.1});
  odo.update(0.0, 10.0, 0.0, false, 0.01);
  EXPECT_NEAR(odo.pose().theta, 3.2 - 2 * M_PI, 1e-12);
  odo.update(std::nan(""), 1.0, 0.0, false, 0.01);
  odo.update(1.0, 1.0, 0.0, false, -1.0);
  EXPECT_NEAR(odo.pose().theta, 3.2 - 2 * M_PI, 1e-12);
  EXPECT_NEAR(wrap_pi(M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_pi(-M_PI), M_PI, 1e-12);
}
