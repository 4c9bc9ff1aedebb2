#include "browser.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <random>
#include <system_error>
#include <thread>

namespace botlab::testing {

using nlohmann::json;
namespace fs = std::filesystem;

std::optional<std::string> Browser::find_chromium() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  dirs += ":/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = dirs.find(':', start);
    const std::string dir = dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
    for (const char* name : {"chromium", "chromium-browser"}) {
      const std::string candidate = dir + "/" + name;
      if (!dir.empty() && access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return std::nullopt;
}

Browser::Browser(int width, int height) {
  const auto exe = find_chromium();
  if (!exe) {
    error_ = "chromium not found (scripts/setup.sh installs the Debian package 'chromium')";
    return;
  }
  std::random_device rd;
  profile_ = fs::temp_directory_path() / ("botlab_chromium_" + std::to_string(getpid()) + "_" + std::to_string(rd()));
  std::error_code ec;
  fs::create_directories(profile_, ec);
  if (ec) {
    error_ = "cannot create " + profile_.string();
    return;
  }
  int in[2], out[2];  // in: parent -> chromium (its fd 3); out: chromium (its fd 4) -> parent
  if (pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0) {
    error_ = "pipe failed";
    return;
  }
  const std::vector<std::string> args = {
      *exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--no-first-run",
      "--no-default-browser-check", "--disable-extensions", "--disable-background-networking",
      "--disable-component-update", "--disable-sync", "--disable-default-apps", "--mute-audio", "--hide-scrollbars",
      "--disable-background-timer-throttling", "--disable-renderer-backgrounding",
      "--disable-backgrounding-occluded-windows", "--force-device-scale-factor=1", "--remote-debugging-pipe",
      "--window-size=" + std::to_string(width) + "," + std::to_string(height), "--user-data-dir=" + profile_.string(),
      "about:blank"};
  const std::string log = (profile_ / "chromium.log").string();
  pid_ = fork();
  if (pid_ == 0) {
    setpgid(0, 0);  // its own group: the whole browser is killed at once
    // Move the pipe ends out of the way, then onto 3 and 4 (dup2 clears O_CLOEXEC).
    const int r = fcntl(in[0], F_DUPFD, 10), w = fcntl(out[1], F_DUPFD, 10);
    dup2(r, 3);
    dup2(w, 4);
    const int logfd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (logfd >= 0) {
      dup2(logfd, STDOUT_FILENO);
      dup2(logfd, STDERR_FILENO);
    }
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, STDIN_FILENO);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  to_browser_ = in[1];
  from_browser_ = out[0];
  if (pid_ < 0) {
    error_ = "fork failed";
    return;
  }
  setpgid(pid_, pid_);  // also from here, so the group exists before we might kill it
  signal(SIGPIPE, SIG_IGN);

  // The first page target (about:blank), then a flat session on it.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (target_.empty() && std::chrono::steady_clock::now() < deadline) {
    const auto targets = call("Target.getTargets", json::object(), false, 10.0);
    if (!targets) return;
    for (const auto& t : (*targets)["targetInfos"]) {
      if (t.value("type", "") == "page") target_ = t.value("targetId", "");
    }
    if (target_.empty()) {
      // The page target appears a moment after the browser answers: ask again shortly.
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  if (target_.empty()) {
    error_ = "chromium opened no page";
    return;
  }
  const auto attached = call("Target.attachToTarget", {{"targetId", target_}, {"flatten", true}}, false);
  if (!attached) return;
  session_ = (*attached).value("sessionId", "");
  if (!call("Page.enable") || !call("Runtime.enable")) return;
  call("Emulation.setDeviceMetricsOverride",
       {{"width", width}, {"height", height}, {"deviceScaleFactor", 1}, {"mobile", false}});
}

Browser::~Browser() { shutdown(); }

void Browser::shutdown() {
  if (to_browser_ >= 0) close(to_browser_);
  if (from_browser_ >= 0) close(from_browser_);
  to_browser_ = from_browser_ = -1;
  if (pid_ > 0) {
    kill(-pid_, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    bool reaped = false;
    while (std::chrono::steady_clock::now() < deadline) {
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
        reaped = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill(-pid_, SIGKILL);  // whatever is left of the group (renderers, zygotes)
    if (!reaped) waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  if (!profile_.empty()) {
    std::error_code ec;
    fs::remove_all(profile_, ec);
    profile_.clear();
  }
}

bool Browser::read_until(std::chrono::steady_clock::time_point deadline, int64_t id, json& reply) {
  for (;;) {
    size_t nul;
    while ((nul = buffer_.find('\0')) != std::string::npos) {
      json msg = json::parse(buffer_.substr(0, nul), nullptr, false);
      buffer_.erase(0, nul + 1);
      if (!msg.is_discarded() && msg.contains("id") && msg["id"].is_number_integer() && msg["id"].get<int64_t>() == id) {
        reply = std::move(msg);
        return true;
      }
      // Events and replies to earlier commands are not needed.
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return false;
    pollfd pfd{from_browser_, POLLIN, 0};
    const int rc = poll(&pfd, 1, static_cast<int>(left));
    if (rc < 0 && errno == EINTR) continue;
    if (rc <= 0) return false;
    char buf[65536];
    const ssize_t n = read(from_browser_, buf, sizeof(buf));
    if (n <= 0) return false;  // the browser went away
    buffer_.append(buf, static_cast<size_t>(n));
  }
}

std::optional<json> Browser::call(const std::string& method, const json& params, bool on_page, double timeout_s) {
  if (to_browser_ < 0) return std::nullopt;
  const int64_t id = next_id_++;
  json cmd = {{"id", id}, {"method", method}, {"params", params}};
  if (on_page && !session_.empty()) cmd["sessionId"] = session_;
  std::string text = cmd.dump();
  text.push_back('\0');
  size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = write(to_browser_, text.data() + off, text.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error_ = method + ": cannot write to chromium";
      return std::nullopt;
    }
    off += static_cast<size_t>(n);
  }
  json reply;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                               std::chrono::duration<double>(timeout_s));
  if (!read_until(deadline, id, reply)) {
    error_ = method + ": no reply from chromium";
    return std::nullopt;
  }
  if (reply.contains("error")) {
    error_ = method + ": " + reply["error"].dump();
    return std::nullopt;
  }
  return reply.value("result", json::object());
}

bool Browser::navigate(const std::string& url) {
  const auto r = call("Page.navigate", {{"url", url}});
  return r && !r->contains("errorText");
}

std::optional<json> Browser::eval(const std::string& expression) {
  const auto r = call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}, {"awaitPromise", true}});
  if (!r || r->contains("exceptionDetails")) return std::nullopt;
  return (*r)["result"].value("value", json());
}

bool Browser::wait_true(const std::string& expression, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                               std::chrono::duration<double>(timeout_s));
  while (std::chrono::steady_clock::now() < deadline) {
    const auto v = eval("!!(" + expression + ")");
    if (v && v->is_boolean() && v->get<bool>()) return true;
    if (to_browser_ < 0 || pid_ <= 0 || waitpid(pid_, nullptr, WNOHANG) == pid_) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // poll interval, not synchronisation
  }
  return false;
}

std::vector<uint8_t> Browser::screenshot_png() {
  const auto r = call("Page.captureScreenshot", {{"format", "png"}});
  if (!r || !(*r)["data"].is_string()) return {};
  static const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<uint8_t> out;
  uint32_t acc = 0;
  int bits = 0;
  for (const char c : (*r)["data"].get<std::string>()) {
    const auto pos = alphabet.find(c);
    if (pos == std::string::npos) continue;  // padding
    acc = (acc << 6) | static_cast<uint32_t>(pos);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<uint8_t>((acc >> bits) & 0xFF));
    }
  }
  return out;
}

void Browser::click(double x, double y) {
  call("Input.dispatchMouseEvent", {{"type", "mouseMoved"}, {"x", x}, {"y", y}});
  call("Input.dispatchMouseEvent", {{"type", "mousePressed"}, {"x", x}, {"y", y}, {"button", "left"}, {"clickCount", 1}});
  call("Input.dispatchMouseEvent", {{"type", "mouseReleased"}, {"x", x}, {"y", y}, {"button", "left"}, {"clickCount", 1}});
}

void Browser::key(const std::string& type, const std::string& key, const std::string& code, int virtual_key) {
  json p = {{"type", type}, {"key", key}, {"code", code}, {"windowsVirtualKeyCode", virtual_key}};
  if (type == "keyDown" && key.size() == 1) p["text"] = key;
  call("Input.dispatchKeyEvent", p);
}

bool Browser::close_page() {
  const bool ok = call("Target.closeTarget", {{"targetId", target_}}, false).has_value();
  session_.clear();
  return ok;
}

}  // namespace botlab::testing
