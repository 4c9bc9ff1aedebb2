#pragma once
// Wall-clock rates measured inside integration tests are figures: the tests print them and
// assert them only when run as benchmarks (the "bench" ctest entries set BOTLAB_ASSERT_RATES=1),
// so a loaded machine cannot fail the test suite on speed alone.
#include <cstdlib>

namespace botlab::testing {

inline bool assert_rates() {
  const char* e = std::getenv("BOTLAB_ASSERT_RATES");
  return e != nullptr && e[0] == '1';
}

}  // namespace botlab::testing
