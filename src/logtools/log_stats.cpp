#include "logtools/log_stats.hpp"

#include <cstdio>

#include "common/lcm_log.hpp"

namespace botlab::logtools {

double ChannelStats::rate() const {
  return messages > 1 && last > first ? (messages - 1) / ((last - first) * 1e-6) : 0.0;
}

LogStats scan_log(const std::string& path) {
  LogStats s;
  LogReader reader(path);
  int64_t prev = INT64_MIN;
  while (auto ev = reader.next()) {
    if (s.events == 0) s.first = ev->timestamp;
    ++s.events;
    s.last = std::max(s.last, ev->timestamp);
    if (ev->timestamp < prev) ++s.out_of_order;
    prev = ev->timestamp;
    ChannelStats& c = s.channels[ev->channel];
    if (c.messages == 0) c.first = ev->timestamp;
    ++c.messages;
    c.bytes += static_cast<int64_t>(ev->data.size());
    c.last = ev->timestamp;
  }
  s.truncated = reader.truncated();
  s.truncated_at = reader.truncated_at();
  return s;
}

std::string format_stats(const LogStats& s) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-24s %10s %12s %10s\n", "channel", "messages", "bytes", "rate (Hz)");
  out += line;
  for (const auto& [name, c] : s.channels) {
    std::snprintf(line, sizeof line, "%-24s %10lld %12lld %10.2f\n", name.c_str(), static_cast<long long>(c.messages),
                  static_cast<long long>(c.bytes), c.rate());
    out += line;
  }
  std::snprintf(line, sizeof line, "%lld events, %.3f s%s\n", static_cast<long long>(s.events), s.duration(),
                s.out_of_order ? (", " + std::to_string(s.out_of_order) + " out of order").c_str() : "");
  out += line;
  if (s.truncated) {
    std::snprintf(line, sizeof line, "log is TRUNCATED: it ends mid-event at byte %lld\n", static_cast<long long>(s.truncated_at));
    out += line;
  }
  return out;
}

}  // namespace botlab::logtools
