#pragma once
// A headless Chromium for tests, driven over the DevTools protocol on a pipe
// (--remote-debugging-pipe: commands on fd 3, replies on fd 4, each a JSON text ending in NUL).
// Chromium runs in its own process group; the destructor kills the group, reaps the browser and
// removes the temporary profile. Every wait has a deadline; nothing sleeps to synchronise.
#include <nlohmann/json.hpp>
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace botlab::testing {

class Browser {
 public:
  /// The chromium executable (PATH, then /usr/bin), or nullopt.
  static std::optional<std::string> find_chromium();

  /// Starts chromium with a page of the given size; check ok() and error().
  Browser(int width, int height);
  ~Browser();
  Browser(const Browser&) = delete;
  Browser& operator=(const Browser&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  pid_t pid() const { return pid_; }

  /// A DevTools command; the result object, or nullopt on an error reply or timeout (error() says).
  std::optional<nlohmann::json> call(const std::string& method, const nlohmann::json& params = nlohmann::json::object(),
                                     bool on_page = true, double timeout_s = 15.0);

  bool navigate(const std::string& url);
  /// Evaluates a JavaScript expression on the page; its value (by value), or nullopt on an exception.
  std::optional<nlohmann::json> eval(const std::string& expression);
  /// Polls `expression` until it is truthy; false at the deadline.
  bool wait_true(const std::string& expression, double timeout_s);
  /// PNG bytes of the page.
  std::vector<uint8_t> screenshot_png();
  void click(double x, double y);
  void key(const std::string& type, const std::string& key, const std::string& code, int virtual_key);
  /// Closes the page (as a user closing the tab); the browser keeps running.
  bool close_page();

 private:
  bool read_until(std::chrono::steady_clock::time_point deadline, int64_t id, nlohmann::json& reply);
  void shutdown();

  std::string error_;
  pid_t pid_ = -1;
  int to_browser_ = -1, from_browser_ = -1;
  std::filesystem::path profile_;
  std::string buffer_;
  int64_t next_id_ = 1;
  std::string session_, target_;
};

}  // namespace botlab::testing
