#pragma once
// The plant's random numbers: botlab's transforms (common/random.hpp) on a xoshiro256** engine
// seeded by splitmix64. Its stream is what the committed simulator logs hold, so it stays.
#include <cstdint>

#include "common/random.hpp"

namespace botlab::plant {

class Xoshiro256 {
 public:
  explicit Xoshiro256(uint64_t seed);
  uint64_t operator()();

 private:
  uint64_t s_[4];
};

using Rng = BasicRng<Xoshiro256>;

}  // namespace botlab::plant
