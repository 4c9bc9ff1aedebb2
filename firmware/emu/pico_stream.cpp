#include "firmware/emu/pico_stream.hpp"

#include <fmt/format.h>

#include <array>

namespace botlab::firmware {

PicoStream::PicoStream(EmulatedPico& pico, double garbage_bytes_per_s, uint64_t seed)
    : pico_(pico), garbage_bytes_per_s_(garbage_bytes_per_s > 0.0 ? garbage_bytes_per_s : 0.0), garbage_rng_(seed) {
  queued_.reserve(kMaxQueued);
}

void PicoStream::period(double dt, const Read& read, const Write& write) {
  ++counters_.periods;
  std::array<uint8_t, protocol::FirmwareLink::kMaxTelemetryBytes> tx{};
  const std::size_t n = pico_.tick(dt, tx.data(), tx.size());

  std::array<uint8_t, 4096> rx{};
  for (long r; (r = read(rx.data(), rx.size())) > 0;) {
    pico_.receive(rx.data(), static_cast<std::size_t>(r));
    counters_.bytes_in += static_cast<uint64_t>(r);
  }

  if (n > 0) {
    if (queued_.size() + n + 256 > kMaxQueued) {
      ++counters_.bursts_dropped;
    } else {
      queued_.insert(queued_.end(), tx.begin(), tx.begin() + static_cast<std::ptrdiff_t>(n));
      garbage_credit_ += garbage_bytes_per_s_ * dt;
      while (garbage_credit_ >= 1.0) {
        queued_.push_back(static_cast<uint8_t>(garbage_rng_.next_u64() & 0xFF));
        ++counters_.garbage_injected;
        garbage_credit_ -= 1.0;
      }
    }
  }
  while (!queued_.empty()) {
    const long w = write(queued_.data(), queued_.size());
    if (w <= 0) {
      if (w < 0) ++counters_.write_errors;
      break;
    }
    counters_.bytes_out += static_cast<uint64_t>(w);
    queued_.erase(queued_.begin(), queued_.begin() + w);
  }
}

std::string PicoStream::counters_line(uint64_t overruns) const {
  const auto& d = pico_.link().decoder_stats();
  const auto& s = pico_.firmware().status();
  const auto& pose = pico_.plant().state().pose;
  return fmt::format(
      "ticks={} overruns={} bytes_out={} bursts_dropped={} garbage_injected={} write_errors={} bytes_in={} "
      "frames_in={} bytes_discarded={} bad_header_checksum={} bad_payload_checksum={} unknown_topic={} bad_length={} "
      "wrong_direction={} timesyncs={} commands={} commands_ignored={} timesync_losses={} command_timeouts={} mode={} "
      "true_x={:.4f} true_y={:.4f} true_theta={:.4f}",
      s.ticks, overruns, counters_.bytes_out, counters_.bursts_dropped, counters_.garbage_injected,
      counters_.write_errors, d.bytes_in, d.frames_ok, d.bytes_discarded, d.bad_header_checksum,
      d.bad_payload_checksum, d.unknown_topic, d.bad_length, pico_.link().stats().wrong_direction, s.timesyncs,
      s.commands_accepted, s.commands_ignored, s.timesync_losses, s.command_timeouts, to_string(s.mode), pose.x,
      pose.y, pose.theta);
}

}  // namespace botlab::firmware
