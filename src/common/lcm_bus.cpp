#include "common/lcm_bus.hpp"

#include <spdlog/spdlog.h>

#include <cerrno>
#include <stdexcept>

namespace botlab {

struct LcmBus::Handler {
  LcmBus* bus = nullptr;
  std::string channel;
  std::function<void(const void*, int64_t)> callback;
  static void dispatch(const lcm_recv_buf_t* rbuf, const char* /*channel*/, void* user) {
    auto* h = static_cast<Handler*>(user);
    // LCM is C: an exception must not unwind through it. Whatever a callback throws (a hostile
    // message tripping a check deep down, bad_alloc on an absurd size) is counted and dropped.
    try {
      h->callback(rbuf->data, rbuf->data_size);
    } catch (const std::exception& e) {
      h->bus->count_handler_exception(h->channel, e.what());
    } catch (...) {
      h->bus->count_handler_exception(h->channel, "unknown exception");
    }
  }
};

LcmBus::LcmBus(const std::string& url) : lcm_(lcm_create(url.c_str())), url_(url) {
  if (lcm_ == nullptr) {
    throw std::runtime_error("cannot initialise LCM with URL '" + url + "'");
  }
}

LcmBus::~LcmBus() { lcm_destroy(lcm_); }

void LcmBus::subscribe_raw(const std::string& channel, std::function<void(const void*, int64_t)> callback) {
  auto handler = std::make_unique<Handler>();
  handler->bus = this;
  handler->channel = channel;
  handler->callback = std::move(callback);
  lcm_subscribe(lcm_, channel.c_str(), &Handler::dispatch, handler.get());
  handlers_.push_back(std::move(handler));
}

void LcmBus::publish_raw(const std::string& channel, const void* data, int64_t size) {
  lcm_publish(lcm_, channel.c_str(), data, static_cast<unsigned int>(size));
}

int LcmBus::handle_timeout(int timeout_ms) {
  errno = 0;
  const int rc = lcm_handle_timeout(lcm_, timeout_ms);
  // A signal (SIGTERM, SIGINT: the caller's stop flag) interrupts the wait; that is no failure.
  if (rc < 0 && errno == EINTR) return 0;
  return rc;
}

int LcmBus::fileno() { return lcm_get_fileno(lcm_); }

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

void LcmBus::count_handler_exception(const std::string& channel, const char* what) {
  int64_t n = 0;
  {
    std::lock_guard lock(mutex_);
    n = ++handler_exceptions_[channel];
  }
  if ((n & (n - 1)) == 0) {
    spdlog::warn("dropped {} message(s) on {}: the handler threw: {}", n, channel, what);
  }
}

std::map<std::string, int64_t> LcmBus::handler_exceptions() const {
  std::lock_guard lock(mutex_);
  return handler_exceptions_;
}

int64_t LcmBus::total_handler_exceptions() const {
  std::lock_guard lock(mutex_);
  int64_t total = 0;
  for (const auto& [_, n] : handler_exceptions_) total += n;
  return total;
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
