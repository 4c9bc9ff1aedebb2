#pragma once
// A typed wrapper over LCM: subscribe with a callback taking the decoded message, publish a
// message. Messages that fail to decode are counted per channel and logged (rate-limited), never
// fatal. An exception thrown by a callback never escapes into LCM (or out of handle_timeout): it
// is caught, counted per channel and logged the same way.
//
// Built on LCM's C API: the C++ wrapper's subscription callbacks (lcm-cpp-impl.hpp, LCM 1.4 in
// Debian 12) receive a wrong user pointer when compiled with -fsanitize=undefined, which would
// make our sanitizer build crash in LCM's own header. Use LcmBus, not lcm::LCM::subscribe.
#include <lcm/lcm.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "common/lcm_codec.hpp"

namespace botlab {

class LcmBus {
 public:
  /// Throws std::runtime_error naming the URL if LCM cannot be initialised.
  explicit LcmBus(const std::string& url);
  LcmBus(const LcmBus&) = delete;
  LcmBus& operator=(const LcmBus&) = delete;
  ~LcmBus();

  template <class Msg>
  void subscribe(const std::string& channel, std::function<void(const Msg&)> callback) {
    subscribe_raw(channel, [this, channel, cb = std::move(callback)](const void* data, int64_t size) {
      auto msg = decode_message<Msg>(data, size);
      if (!msg) {
        count_decode_failure(channel, Msg::getTypeName());
        return;
      }
      cb(*msg);
    });
  }

  /// Raw bytes, for forwarding and logging.
  void subscribe_raw(const std::string& channel, std::function<void(const void* data, int64_t size)> callback);

  template <class Msg>
  void publish(const std::string& channel, const Msg& msg) {
    const auto buf = encode_message(msg);
    publish_raw(channel, buf.data(), static_cast<int64_t>(buf.size()));
  }
  void publish_raw(const std::string& channel, const void* data, int64_t size);

  /// Handles messages for up to timeout_ms; returns the number handled (0 on timeout or when a
  /// signal interrupted the wait), <0 on error.
  int handle_timeout(int timeout_ms);
  int fileno();

  /// Decode failures seen so far, per channel.
  std::map<std::string, int64_t> decode_failures() const;
  int64_t total_decode_failures() const;
  /// Exceptions thrown by callbacks (caught), per channel.
  std::map<std::string, int64_t> handler_exceptions() const;
  int64_t total_handler_exceptions() const;

 private:
  struct Handler;
  void count_decode_failure(const std::string& channel, const char* type_name);
  void count_handler_exception(const std::string& channel, const char* what);

  lcm_t* lcm_ = nullptr;
  std::string url_;
  std::vector<std::unique_ptr<Handler>> handlers_;
  mutable std::mutex mutex_;
  std::map<std::string, int64_t> decode_failures_;
  std::map<std::string, int64_t> handler_exceptions_;
};

}  // namespace botlab
