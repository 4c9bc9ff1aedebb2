#pragma once
// A botlab_viewer process on its own LCM and TCP port, with an LCM bus to feed it and watch what
// it publishes (integration tests). Ports: LCM 8050-8099, TCP 18050-18099, one pair per test.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <thread>
#include <vector>

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "common/lcm_bus.hpp"
#include "support/process_helpers.hpp"

namespace botlab::testing {

inline bool tcp_port_open(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0;
  close(fd);
  return ok;
}

class ViewerRig {
 public:
  explicit ViewerRig(int slot, const std::vector<std::string>& extra_args = {})
      : lcm_url_("udpm://239.255.76.67:" + std::to_string(8050 + slot) + "?ttl=0"), port_(18050 + slot) {
    std::vector<std::string> argv = {std::string(BOTLAB_BIN_DIR) + "/botlab_viewer", "--lcm-url", lcm_url_, "--port",
                                     std::to_string(port_), "--address", "127.0.0.1"};
    argv.insert(argv.end(), extra_args.begin(), extra_args.end());
    log_ = "/tmp/botlab_viewer_test_" + std::to_string(getpid()) + "_" + std::to_string(slot) + ".log";
    pid_ = fork();
    if (pid_ == 0) {
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      const int fd = open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
      }
      execv(args[0], args.data());
      _exit(127);
    }
    bus_ = std::make_unique<LcmBus>(lcm_url_);
    up_ = wait_for([&] { return tcp_port_open(port_); }, 20.0);
  }
  ~ViewerRig() {
    stop();
    std::remove(log_.c_str());
  }
  /// SIGTERM, then reaps (SIGKILL after 5 s). The exit status, or -1 if it had to be killed.
  int stop() {
    if (pid_ <= 0) return status_;
    kill(pid_, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (std::chrono::steady_clock::now() < deadline) {
      int st = 0;
      if (waitpid(pid_, &st, WNOHANG) == pid_) {
        pid_ = -1;
        status_ = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
        return status_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
    return -1;
  }
  /// Resident memory of the viewer, kB (0 if unknown).
  long rss_kb() const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
    std::string key;
    while (in >> key) {
      if (key == "VmRSS:") {
        long kb = 0;
        in >> kb;
        return kb;
      }
      std::getline(in, key);
    }
    return 0;
  }
  std::string log() const {
    std::ifstream in(log_);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  bool up() const { return up_; }
  int port() const { return port_; }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/"; }
  LcmBus& bus() { return *bus_; }

  /// Handles LCM while polling `condition` (and running `each` between polls) until the deadline.
  bool pump_until(const std::function<bool()>& condition, double timeout_s, const std::function<void()>& each = {}) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
      if (condition()) return true;
      if (each) each();
      bus_->handle_timeout(10);
    }
    return condition();
  }

 private:
  std::string lcm_url_;
  int port_;
  std::string log_;
  pid_t pid_ = -1;
  int status_ = -1;
  std::unique_ptr<LcmBus> bus_;
  bool up_ = false;
};

}  // namespace botlab::testing
