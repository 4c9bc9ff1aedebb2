#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "common/random.hpp"

namespace botlab {
namespace {

TEST(Rng, TheEngineIsTheStandardsMt19937_64) {
  // The C++ standard fixes mt19937_64's sequence: its 10000th value from the default seed
  // (5489) is 9981545732273789042 ([rand.predef]), with every standard library.
  Rng rng(5489);
  uint64_t v = 0;
  for (int i = 0; i < 10000; ++i) v = rng.next_u64();
  EXPECT_EQ(v, 9981545732273789042ULL);
}

TEST(Rng, TheTransformsAreOurOwnAndGiveTheSameNumbersForASeed) {
  // uniform() is the engine's top 53 bits; normal() is Box-Muller on two uniforms. Both are
  // computed here from the raw engine, so nothing depends on std:: distributions.
  Rng a(42);
  std::mt19937_64 e(42);
  const uint64_t w1 = e(), w2 = e(), w3 = e();
  EXPECT_DOUBLE_EQ(a.uniform(), static_cast<double>(w1 >> 11) / 9007199254740992.0);
  const double u1 = static_cast<double>(w2 >> 11) / 9007199254740992.0;
  const double u2 = static_cast<double>(w3 >> 11) / 9007199254740992.0;
  const double r = std::sqrt(-2.0 * std::log(u1));
  EXPECT_NEAR(a.normal(), r * std::cos(6.283185307179586 * u2), 1e-15);
  EXPECT_NEAR(a.normal(), r * std::sin(6.283185307179586 * u2), 1e-15);  // the pair's second value
  Rng b(42), c(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(b.normal(), c.normal());
}

TEST(Rng, DrawsHaveTheirDistributions) {
  Rng rng(7);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0, usum = 0.0;
  int counts[5] = {};
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal(2.0, 0.5);
    sum += x;
    sum2 += x * x;
    const double u = rng.uniform(-1.0, 3.0);
    ASSERT_GE(u, -1.0);
    ASSERT_LT(u, 3.0);
    usum += u;
    const uint64_t k = rng.below(5);
    ASSERT_LT(k, 5u);
    ++counts[k];
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 2.0, 0.01);
  EXPECT_NEAR(sd, 0.5, 0.01);
  EXPECT_NEAR(usum / n, 1.0, 0.02);
  for (int c : counts) EXPECT_NEAR(c, n / 5, n / 100);
  EXPECT_EQ(rng.below(0), 0u);
  EXPECT_FALSE(rng.bernoulli(0.0));
  EXPECT_TRUE(rng.bernoulli(1.0));
}

}  // namespace
}  // namespace botlab
