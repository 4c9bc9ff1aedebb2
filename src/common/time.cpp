#include "common/time.hpp"

#include <time.h>

#include <algorithm>
#include <cerrno>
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

namespace {
int64_t monotonic_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}
}  // namespace

PeriodicTimer::PeriodicTimer(double period_s)
    : period_ns_(std::max<int64_t>(1, static_cast<int64_t>(std::llround(period_s * 1e9)))), next_ns_(monotonic_ns()) {}

bool PeriodicTimer::wait() {
  next_ns_ += period_ns_;
  const int64_t now = monotonic_ns();
  if (now - next_ns_ > period_ns_) {
    ++overruns_;
    next_ns_ = now;
  }
  const timespec deadline{static_cast<time_t>(next_ns_ / 1'000'000'000), static_cast<long>(next_ns_ % 1'000'000'000)};
  return clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) != EINTR;
}

}  // namespace botlab
