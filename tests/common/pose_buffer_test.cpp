#include <gtest/gtest.h>

#include <cmath>

#include "common/pose_buffer.hpp"

namespace botlab {
namespace {

TEST(PoseBuffer, InterpolatesAndRefusesDisorder) {
  PoseBuffer buf;
  EXPECT_TRUE(buf.add({1000, {0, 0, 3.0}}));
  EXPECT_TRUE(buf.add({2000, {1, 0, -3.0}}));
  EXPECT_FALSE(buf.add({2000, {5, 5, 0}}));
  EXPECT_FALSE(buf.add({1500, {5, 5, 0}}));
  EXPECT_FALSE(buf.add({3000, {NAN, 0, 0}}));
  EXPECT_FALSE(buf.at(1500, 100));  // samples 1000 µs apart: a gap for max_gap 100
  const auto p = buf.at(1500, 1000);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 0.5, 1e-12);
  EXPECT_NEAR(std::abs(p->theta), M_PI, 1e-9);  // across the wrap, not through 0
  EXPECT_FALSE(buf.at(5000, 100));
  EXPECT_TRUE(buf.at(2050, 100));
}

TEST(PoseBuffer, BetweenNeverExtrapolatesAndNearestKeepsItsTolerance) {
  PoseBuffer buf;
  ASSERT_TRUE(buf.add({1000, {0, 0, 0}}));
  ASSERT_TRUE(buf.add({2000, {1, 0, 0}}));
  ASSERT_TRUE(buf.add({5000, {4, 0, 0}}));
  EXPECT_FALSE(buf.between(999));
  EXPECT_FALSE(buf.between(5001));
  EXPECT_NEAR(buf.between(1500)->x, 0.5, 1e-12);
  EXPECT_NEAR(buf.between(2000)->x, 1.0, 1e-12);  // a stored stamp exactly
  EXPECT_FALSE(buf.between(3000, 2000));           // neighbours 3000 µs apart
  EXPECT_NEAR(buf.between(3000, 3000)->x, 2.0, 1e-12);
  EXPECT_NEAR(buf.nearest(2400, 500)->x, 1.0, 1e-12);
  EXPECT_NEAR(buf.nearest(4000, 1000)->x, 4.0, 1e-12);
  EXPECT_FALSE(buf.nearest(3500, 1000));
  EXPECT_EQ(buf.oldest(), 1000);
  EXPECT_EQ(buf.newest(), 5000);
}

TEST(PoseBuffer, KeepsItsCountAndTimeSpan) {
  PoseBuffer by_count(3), by_span(1000, 2000);
  for (int64_t t = 1000; t <= 10000; t += 1000) {
    by_count.add({t, {static_cast<double>(t), 0, 0}});
    by_span.add({t, {static_cast<double>(t), 0, 0}});
  }
  EXPECT_EQ(by_count.size(), 3u);
  EXPECT_EQ(by_count.oldest(), 8000);
  EXPECT_EQ(by_span.oldest(), 8000);  // 2000 µs before the newest
  PoseBuffer sparse(1000, 2000);  // at least two stay even when they are farther apart
  sparse.add({0, {}});
  sparse.add({1'000'000, {}});
  EXPECT_EQ(sparse.size(), 2u);
  const PoseBuffer from = PoseBuffer::from({{3, {}}, {1, {}}, {5, {}}, {5, {}}, {7, {NAN, 0, 0}}});
  EXPECT_EQ(from.size(), 2u);  // 3 and 5: out of order, duplicate and non-finite dropped
}

}  // namespace
}  // namespace botlab
