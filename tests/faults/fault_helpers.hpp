#pragma once
// Shared by the fault tests that talk LCM: the udpm URL of a port in this suite's range
// (7900-7949), and spinning a bus until a condition holds while re-publishing stimuli.
#include <chrono>
#include <functional>
#include <string>

#include "common/lcm_bus.hpp"

namespace botlab::faults {

inline std::string udpm_url(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

/// Handles `bus` until done() or the timeout, calling tick() every 50 ms (re-publishing).
inline bool spin_until(LcmBus& bus, double timeout_s, const std::function<bool()>& done,
                       const std::function<void()>& tick = {}) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  auto next_tick = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    if (tick && std::chrono::steady_clock::now() >= next_tick) {
      tick();
      next_tick += std::chrono::milliseconds(50);
    }
    bus.handle_timeout(10);
  }
  return done();
}

}  // namespace botlab::faults
