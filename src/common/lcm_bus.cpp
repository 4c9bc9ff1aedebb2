#include "common/lcm_bus.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>

namespace botlab {

struct LcmBus::Handler {
  std::function<void(const void*, int64_t)> callback;
  void handle(const lcm::ReceiveBuffer* rbuf, const std::string& /*channel*/) {
    callback(rbuf->data, rbuf->data_size);
  }
};

LcmBus::LcmBus(const std::string& url) : lcm_(url), url_(url) {
  if (!lcm_.good()) {
    throw std::runtime_error("cannot initialise LCM with URL '" + url + "'");
  }
}

LcmBus::~LcmBus() = default;

void LcmBus::subscribe_raw(const std::string& channel, std::function<void(const void*, int64_t)> callback) {
  auto handler = std::make_unique<Handler>();
  handler->callback = std::move(callback);
  lcm_.subscribe(channel, &Handler::handle, handler.get());
  handlers_.push_back(std::move(handler));
}

void LcmBus::publish_raw(const std::string& channel, const void* data, int64_t size) {
  lcm_.publish(channel, data, static_cast<unsigned int>(size));
}

int LcmBus::handle_timeout(int timeout_ms) { return lcm_.handleTimeout(timeout_ms); }

void LcmBus::count_decode_failure(const std::string& channel, const char* type_name) {
  int64_t n = 0;
  {
    std::lock_guard lock(mutex_);
    n = ++decode_failures_[channel];
  }
  // Log the first failure and then every power of two, so a flood cannot drown the log.
  if ((n & (n - 1)) == 0) {
    spdlog::warn("dropped {} message(s) on {} that failed to decode as {}", n, channel, type_name);
  }
}

std::map<std::string, int64_t> LcmBus::decode_failures() const {
  std::lock_guard lock(mutex_);
  return decode_failures_;
}

int64_t LcmBus::total_decode_failures() const {
  std::lock_guard lock(mutex_);
  int64_t total = 0;
  for (const auto& [_, n] : decode_failures_) total += n;
  return total;
}

}  // namespace botlab
