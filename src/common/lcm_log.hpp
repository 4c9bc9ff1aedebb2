#pragma once
// Reading and writing LCM log files (lcm::LogFile). A missing file or one that cannot be written
// is a LogError; a log that ends mid-event is reported (truncated()) rather than crashing.
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/lcm_codec.hpp"

namespace lcm {
class LogFile;
}

namespace botlab {

class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LogEvent {
  int64_t eventnum = 0;
  int64_t timestamp = 0;  // µs, when the logger received the message
  std::string channel;
  std::vector<uint8_t> data;

  template <class Msg>
  std::optional<Msg> decode() const {
    return decode_message<Msg>(data.data(), static_cast<int64_t>(data.size()));
  }
};

class LogReader {
 public:
  /// Throws LogError if the file does not exist or is not readable.
  explicit LogReader(const std::string& path);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  /// The next event, or nullopt at the end of the log (check truncated() then).
  std::optional<LogEvent> next();

  /// True if the log ended with bytes that do not form a complete event.
  bool truncated() const { return truncated_; }
  /// Byte offset at which the incomplete tail starts (valid when truncated()).
  int64_t truncated_at() const { return truncated_at_; }
  int64_t file_size() const { return file_size_; }
  /// Bytes consumed so far (for progress bars).
  int64_t position() const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::unique_ptr<lcm::LogFile> log_;
  int64_t file_size_ = 0;
  bool truncated_ = false;
  int64_t truncated_at_ = -1;
  bool done_ = false;
};

/// Reads a whole log into memory. Throws LogError on a missing file; a truncated tail is
/// dropped and reported through `truncated` if given.
std::vector<LogEvent> read_log(const std::string& path, bool* truncated = nullptr);

class LogWriter {
 public:
  /// Throws LogError if the file cannot be created.
  explicit LogWriter(const std::string& path);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  void write(int64_t timestamp, const std::string& channel, const void* data, int64_t size);

  template <class Msg>
  void write_message(int64_t timestamp, const std::string& channel, const Msg& msg) {
    const auto buf = encode_message(msg);
    write(timestamp, channel, buf.data(), static_cast<int64_t>(buf.size()));
  }
  int64_t events_written() const { return next_eventnum_; }

 private:
  std::string path_;
  std::unique_ptr<lcm::LogFile> log_;
  int64_t next_eventnum_ = 0;
};

}  // namespace botlab
