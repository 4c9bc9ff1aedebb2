#pragma once
// Per-channel statistics of an LCM log (what log_info prints).
#include <cstdint>
#include <map>
#include <string>

namespace botlab::logtools {

struct ChannelStats {
  int64_t messages = 0;
  int64_t bytes = 0;
  int64_t first = 0, last = 0;  // event timestamps, µs
  double rate() const;          // messages per second over the channel's own span
};

struct LogStats {
  std::map<std::string, ChannelStats> channels;
  int64_t events = 0;
  int64_t first = 0, last = 0;
  int64_t out_of_order = 0;  // events whose timestamp is before the previous event's
  bool truncated = false;
  int64_t truncated_at = -1;
  double duration() const { return events > 1 ? (last - first) * 1e-6 : 0.0; }
};

/// Throws botlab::LogError if the file cannot be opened; a truncated tail is reported.
LogStats scan_log(const std::string& path);
std::string format_stats(const LogStats& stats);

}  // namespace botlab::logtools
