#pragma once
// A small seeded random number generator (xoshiro256** seeded by splitmix64, Box-Muller normals)
// whose sequence is the same on every platform and standard library, so a plant run is exactly
// reproducible from its seed.
#include <cstdint>

namespace botlab::plant {

class Rng {
 public:
  explicit Rng(uint64_t seed = 1);
  uint64_t next_u64();
  /// Uniform in [0, 1).
  double uniform();
  /// Standard normal N(0, 1).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

 private:
  uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace botlab::plant
