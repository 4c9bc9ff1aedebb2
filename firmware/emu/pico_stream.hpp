#pragma once
// The emulated Pico on a byte stream, one control period at a time, with no I/O of its own (the
// caller passes the stream's read and write): what mbot_firmware_emu runs behind its pty.
//
// Per period: one tick with the measured interval; then the host's bytes are read (after the
// tick, so the firmware's clock reads their arrival time as the Pico's free-running clock would);
// then the tick's telemetry, plus garbage bytes at a configured rate for fault tests, is queued
// and written as far as the stream takes it. The queue is bounded: a burst that does not fit is
// dropped whole and counted, so a host that stops reading never blocks the board.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "firmware/emu/emulated_pico.hpp"
#include "firmware/plant/rng.hpp"

namespace botlab::firmware {

class PicoStream {
 public:
  /// Reads up to n bytes into data: the count, 0 when nothing is waiting, < 0 on an error.
  using Read = std::function<long(uint8_t* data, std::size_t n)>;
  /// Writes up to n bytes: the count written, 0 when the stream is full, < 0 on an error.
  using Write = std::function<long(const uint8_t* data, std::size_t n)>;

  struct Counters {
    uint64_t periods = 0;
    uint64_t bytes_in = 0;
    uint64_t bytes_out = 0;
    uint64_t bursts_dropped = 0;
    uint64_t garbage_injected = 0;
    uint64_t write_errors = 0;
  };

  static constexpr std::size_t kMaxQueued = 1 << 16;

  PicoStream(EmulatedPico& pico, double garbage_bytes_per_s, uint64_t seed);

  /// One control period of dt seconds.
  void period(double dt, const Read& read, const Write& write);

  const Counters& counters() const { return counters_; }
  std::size_t queued() const { return queued_.size(); }
  /// Every counter of the stream, the link's decoder and the firmware, and the plant's true pose,
  /// as key=value pairs on one line.
  std::string counters_line(uint64_t overruns) const;

 private:
  EmulatedPico& pico_;
  double garbage_bytes_per_s_;
  plant::Rng garbage_rng_;
  double garbage_credit_ = 0.0;
  std::vector<uint8_t> queued_;
  Counters counters_;
};

}  // namespace botlab::firmware
