#include "common/lcm_log.hpp"

#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace botlab {

LogReader::LogReader(const std::string& path) : path_(path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw LogError("log file '" + path + "' does not exist or is not a regular file");
  }
  file_size_ = static_cast<int64_t>(std::filesystem::file_size(path, ec));
  log_ = std::make_unique<lcm::LogFile>(path, "r");
  if (!log_->good()) {
    throw LogError("cannot open log file '" + path + "' for reading");
  }
}

LogReader::~LogReader() = default;

int64_t LogReader::position() const {
  FILE* f = log_->getFilePtr();
  return f != nullptr ? static_cast<int64_t>(std::ftell(f)) : file_size_;
}

std::optional<LogEvent> LogReader::next() {
  if (done_) {
    return std::nullopt;
  }
  const int64_t before = position();
  const lcm::LogEvent* ev = log_->readNextEvent();
  if (ev == nullptr) {
    done_ = true;
    if (before < file_size_) {
      truncated_ = true;
      truncated_at_ = before;
    }
    return std::nullopt;
  }
  LogEvent out;
  out.eventnum = ev->eventnum;
  out.timestamp = ev->timestamp;
  out.channel = ev->channel;
  if (ev->datalen > 0 && ev->data != nullptr) {
    const auto* bytes = static_cast<const uint8_t*>(ev->data);
    out.data.assign(bytes, bytes + ev->datalen);
  }
  return out;
}

std::vector<LogEvent> read_log(const std::string& path, bool* truncated) {
  LogReader reader(path);
  std::vector<LogEvent> events;
  while (auto ev = reader.next()) {
    events.push_back(std::move(*ev));
  }
  if (truncated != nullptr) {
    *truncated = reader.truncated();
  }
  return events;
}

LogWriter::LogWriter(const std::string& path) : path_(path) {
  log_ = std::make_unique<lcm::LogFile>(path, "w");
  if (!log_->good()) {
    throw LogError("cannot create log file '" + path + "'");
  }
}

LogWriter::~LogWriter() = default;

void LogWriter::write(int64_t timestamp, const std::string& channel, const void* data, int64_t size) {
  lcm::LogEvent ev;
  ev.eventnum = next_eventnum_++;
  ev.timestamp = timestamp;
  ev.channel = channel;
  ev.datalen = static_cast<int32_t>(size);
  ev.data = const_cast<void*>(data);  // lcm::LogFile::writeEvent does not modify the data
  if (log_->writeEvent(&ev) != 0) {
    throw LogError("write to log file '" + path_ + "' failed");
  }
}

}  // namespace botlab
