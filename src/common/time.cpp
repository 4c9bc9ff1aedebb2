#include "common/time.hpp"

#include <chrono>
#include <cmath>

namespace botlab {

int64_t now_utime() {
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

int64_t monotonic_us() {
  using namespace std::chrono;
  return duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count();
}

int64_t seconds_to_utime(double seconds) { return static_cast<int64_t>(std::llround(seconds * 1e6)); }

Stopwatch::Stopwatch() : start_us_(monotonic_us()) {}
void Stopwatch::reset() { start_us_ = monotonic_us(); }
int64_t Stopwatch::elapsed_us() const { return monotonic_us() - start_us_; }
double Stopwatch::elapsed_seconds() const { return static_cast<double>(elapsed_us()) * 1e-6; }

}  // namespace botlab
