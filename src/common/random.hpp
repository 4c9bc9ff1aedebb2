#pragma once
// botlab's random numbers: our own uniform, integer and normal transforms over a seeded engine,
// so that a seed gives the same numbers with every standard library and compiler.
// std::normal_distribution and the other std:: distributions are not used: their algorithms are
// unspecified, so a replay or a simulation would differ between toolchains. Header-only and free
// of other dependencies.
// - botlab::Rng, on std::mt19937_64 (whose sequence the C++ standard fixes): SLAM, the simulator,
//   the tools and the tests' data.
// - the firmware's plant runs the same transforms on a xoshiro256** engine
//   (firmware/plant/rng.hpp): the committed simulator logs are that stream, and logs/ must
//   regenerate identically.
#include <cmath>
#include <cstdint>
#include <random>

namespace botlab {

/// The transforms over any engine whose operator() returns 64 random bits and that is seeded by
/// a uint64_t.
template <class Engine>
class BasicRng {
 public:
  explicit BasicRng(uint64_t seed = 1) : engine_(seed) {}

  /// 64 random bits.
  uint64_t next_u64() { return engine_(); }
  /// Uniform in [0, 1) from the top 53 bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n) (0 for n = 0).
  uint64_t below(uint64_t n) { return n == 0 ? 0 : engine_() % n; }
  bool bernoulli(double p) { return uniform() < p; }

  /// Standard normal (Box-Muller, one value per call, the pair's second value kept).
  double normal() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    constexpr double kTwoPi = 6.283185307179586;
    spare_ = r * std::sin(kTwoPi * u2);
    have_spare_ = true;
    return r * std::cos(kTwoPi * u2);
  }
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

  /// A child seed, for giving each component its own stream.
  uint64_t split() { return engine_(); }

 private:
  Engine engine_;
  bool have_spare_ = false;
  double spare_ = 0.0;
};

using Rng = BasicRng<std::mt19937_64>;

}  // namespace botlab
