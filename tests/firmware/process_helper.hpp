#pragma once
// Starting botlab programs from integration tests: stdout/stderr captured through pipes, lines
// waited for with deadlines, stopped by pid (never by name).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace botlab::testing {

class ChildProcess {
 public:
  ChildProcess(const std::string& program, const std::vector<std::string>& args) {
    int out[2], err[2];
    if (pipe(out) != 0 || pipe(err) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], 1);
      dup2(err[1], 2);
      ::close(out[0]), ::close(out[1]), ::close(err[0]), ::close(err[1]);
      std::vector<char*> argv;
      argv.push_back(const_cast<char*>(program.c_str()));
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(program.c_str(), argv.data());
      _exit(127);
    }
    ::close(out[1]);
    ::close(err[1]);
    out_ = out[0];
    err_ = err[0];
    fcntl(out_, F_SETFL, O_NONBLOCK);
    fcntl(err_, F_SETFL, O_NONBLOCK);
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() {
    stop();
    if (out_ >= 0) ::close(out_);
    if (err_ >= 0) ::close(err_);
  }
  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  void signal(int sig) {
    if (pid_ > 0) ::kill(pid_, sig);
  }
  /// SIGTERM, wait up to 5 s, then SIGKILL. Returns the exit status (or -1).
  int stop() {
    if (pid_ <= 0) return exit_status_;
    ::kill(pid_, SIGTERM);
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    for (;;) {
      const pid_t r = waitpid(pid_, &status, WNOHANG);
      if (r == pid_) break;
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));  // polling interval, not synchronisation
    }
    pid_ = -1;
    exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    drain();
    return exit_status_;
  }
  /// Waits for the child to exit by itself (deadline in seconds); returns exit status or -1.
  int wait_exit(double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (std::chrono::steady_clock::now() < deadline) {
      drain();
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        drain();
        exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        return exit_status_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }
  /// Reads what is available into the captured stdout/stderr text.
  void drain() {
    char buf[4096];
    for (int fd : {out_, err_}) {
      if (fd < 0) continue;
      for (;;) {
        const ssize_t r = ::read(fd, buf, sizeof buf);
        if (r <= 0) break;
        (fd == out_ ? stdout_ : stderr_).append(buf, static_cast<std::size_t>(r));
      }
    }
  }
  /// Waits until `pred(stdout, stderr)` holds or the deadline passes.
  bool wait_for(const std::function<bool(const std::string&, const std::string&)>& pred, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      drain();
      if (pred(stdout_, stderr_)) return true;
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  const std::string& out() const { return stdout_; }
  const std::string& err() const { return stderr_; }

 private:
  pid_t pid_ = -1;
  int out_ = -1, err_ = -1;
  int exit_status_ = -1;
  std::string stdout_, stderr_;
};

/// The value of "key=<number>" in the last line of `text` that contains `marker`; -1 if absent.
inline long long counter_value(const std::string& text, const std::string& marker, const std::string& key) {
  const std::size_t line_start = text.rfind(marker);
  if (line_start == std::string::npos) return -1;
  const std::size_t line_end = text.find('\n', line_start);
  const std::string line = text.substr(line_start, line_end == std::string::npos ? std::string::npos : line_end - line_start);
  const std::string needle = " " + key + "=";
  const std::size_t k = line.find(needle);
  if (k == std::string::npos) return -1;
  return std::stoll(line.substr(k + needle.size()));
}

}  // namespace botlab::testing
