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

/// to - from in microseconds, as a double: exact for real stamps (|utime| < 2^53), and no signed
/// overflow when a hostile message carries a stamp near INT64_MIN or INT64_MAX.
constexpr double span_us(int64_t from, int64_t to) { return static_cast<double>(to) - static_cast<double>(from); }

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

/// Fixed deadlines one period apart on the monotonic clock: wait() sleeps to the next one. A
/// caller that is more than a period late starts afresh from now (the overrun is counted) instead
/// of running a burst of periods to catch up.
class PeriodicTimer {
 public:
  explicit PeriodicTimer(double period_s);
  /// Sleeps to the next deadline. Returns false if a signal interrupted the sleep.
  bool wait();
  uint64_t overruns() const { return overruns_; }

 private:
  int64_t period_ns_;
  int64_t next_ns_;
  uint64_t overruns_ = 0;
};

}  // namespace botlab
