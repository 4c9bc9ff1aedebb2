#pragma once
// Time helpers. botlab stamps everything in microseconds ("utime"), as LCM messages do.
#include <cstdint>

namespace botlab {

/// Wall-clock microseconds since the Unix epoch (what message utime fields carry).
int64_t now_utime();

/// Monotonic microseconds from an arbitrary origin, for measuring intervals.
int64_t monotonic_us();

constexpr double utime_to_seconds(int64_t utime) { return static_cast<double>(utime) * 1e-6; }
int64_t seconds_to_utime(double seconds);

/// Measures elapsed monotonic time.
class Stopwatch {
 public:
  Stopwatch();
  void reset();
  int64_t elapsed_us() const;
  double elapsed_seconds() const;

 private:
  int64_t start_us_;
};

}  // namespace botlab
