#pragma once
// Hostile variants of a good LCM message (encoded, fingerprint first), for the fuzz tests: random
// bytes behind a valid fingerprint, flipped bytes, NaN / Inf / huge floats and extreme integers
// (which also hit the array counts: extreme counts and sizes) written over 4- and 8-byte slots,
// the utime after the fingerprint replaced by a jump (10 s, 1 h, INT64_MAX, INT64_MIN, ...),
// truncation and trailing garbage. Deterministic for a seed.
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace botlab::faults {

class LcmFuzzer {
 public:
  explicit LcmFuzzer(uint64_t seed) : state_(seed) {}

  uint64_t next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  uint64_t below(uint64_t n) { return n == 0 ? 0 : next() % n; }

  /// `good` must be at least 8 bytes (the fingerprint).
  std::vector<uint8_t> mutate(const std::vector<uint8_t>& good, int64_t now_utime) {
    std::vector<uint8_t> m = good;
    const size_t body = m.size() > 8 ? m.size() - 8 : 0;
    switch (below(8)) {
      case 0: {  // random bytes with a valid fingerprint
        m.resize(8 + below(2 * m.size() + 32));
        for (size_t i = 8; i < m.size(); ++i) m[i] = static_cast<uint8_t>(next());
        break;
      }
      case 1: {  // a few flipped bytes
        for (int k = 0, n = 1 + static_cast<int>(below(4)); k < n && body > 0; ++k) {
          m[8 + below(body)] ^= static_cast<uint8_t>(1 + below(255));
        }
        break;
      }
      case 2:
      case 3: {  // special 32-bit values (floats and counts) over a few slots
        static const uint32_t kSpecial32[] = {0x7fc00000u, 0x7f800000u, 0xff800000u, 0x7149f2cau /*1e30f*/,
                                              0xf149f2cau, 0x7fffffffu, 0x80000000u, 0xffffffffu,
                                              0x000f4240u /*1e6*/, 0x00000000u, 0x7f7fffffu};
        for (int k = 0, n = 1 + static_cast<int>(below(3)); k < n && body >= 4; ++k) {
          put_be32(m, 8 + below(body - 3), kSpecial32[below(std::size(kSpecial32))]);
        }
        break;
      }
      case 4: {  // a time jump in the utime that follows the fingerprint
        if (m.size() >= 16) put_be64(m, 8, static_cast<uint64_t>(time_jump(now_utime)));
        break;
      }
      case 5: {  // special 64-bit values (int64 stamps, doubles)
        static const uint64_t kSpecial64[] = {0x7ff8000000000000ull, 0x7ff0000000000000ull, 0xfff0000000000000ull,
                                              0x7fffffffffffffffull, 0x8000000000000000ull, 0xffffffffffffffffull};
        if (body >= 8) put_be64(m, 8 + below(body - 7), kSpecial64[below(std::size(kSpecial64))]);
        break;
      }
      case 6:  // truncated
        m.resize(8 + below(body + 1));
        break;
      default:  // trailing garbage
        for (uint64_t k = 0, n = 1 + below(64); k < n; ++k) m.push_back(static_cast<uint8_t>(next()));
        break;
    }
    return m;
  }

  int64_t time_jump(int64_t now) {
    constexpr int64_t kS = 1'000'000;
    switch (below(9)) {
      case 0: return std::numeric_limits<int64_t>::max();
      case 1: return std::numeric_limits<int64_t>::min();
      case 2: return 0;
      case 3: return -7'000'000'000'000'000'000;
      case 4: return 7'000'000'000'000'000'000;
      case 5: return now + 3600 * kS;
      case 6: return now - 3600 * kS;
      case 7: return now + 10 * kS;
      default: return now - 10 * kS;
    }
  }

 private:
  static void put_be32(std::vector<uint8_t>& m, size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) m[at + i] = static_cast<uint8_t>(v >> (24 - 8 * i));
  }
  static void put_be64(std::vector<uint8_t>& m, size_t at, uint64_t v) {
    for (int i = 0; i < 8; ++i) m[at + i] = static_cast<uint8_t>(v >> (56 - 8 * i));
  }
  uint64_t state_;
};

}  // namespace botlab::faults
