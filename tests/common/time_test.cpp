#include <gtest/gtest.h>

#include "common/time.hpp"

using namespace botlab;

TEST(Time, UtimeIsMicrosecondsSinceEpoch) {
  const int64_t t = now_utime();
  EXPECT_GT(t, int64_t{1600000000} * 1000000);  // after 2020
  EXPECT_LT(t, int64_t{4102444800} * 1000000);  // before 2100
}

TEST(Time, ConversionsRoundTrip) {
  EXPECT_DOUBLE_EQ(utime_to_seconds(1500000), 1.5);
  EXPECT_EQ(seconds_to_utime(1.5), 1500000);
  EXPECT_EQ(seconds_to_utime(-0.000001), -1);
  EXPECT_EQ(seconds_to_utime(utime_to_seconds(1700000000123456)), 1700000000123456);
}

TEST(Time, MonotonicNeverGoesBackwards) {
  int64_t prev = monotonic_us();
  for (int i = 0; i < 1000; ++i) {
    const int64_t t = monotonic_us();
    EXPECT_GE(t, prev);
    prev = t;
  }
  Stopwatch sw;
  EXPECT_GE(sw.elapsed_us(), 0);
  EXPECT_GE(sw.elapsed_seconds(), 0.0);
}
