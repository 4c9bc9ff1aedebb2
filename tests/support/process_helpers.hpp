#pragma once
// Starting and stopping the programs under test (integration tests only): the one process helper
// of every area's tests. A ChildProcess is stopped by its pid (never by name) and always reaped.
//   ChildProcess(argv, output_file)  stdout and stderr go to a file (default /dev/null);
//   ChildProcess(program, args)      stdout and stderr are captured: out(), err(), wait_for().
// run_command() runs a shell command line to completion and returns its status and output;
// read_text_file() reads what a program wrote (its output file, a log, a report).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace botlab::testing {

class ChildProcess {
 public:
  /// Starts argv[0] with argv; its stdout and stderr go to `output_file`.
  explicit ChildProcess(const std::vector<std::string>& argv, const std::string& output_file = "/dev/null") {
    pid_ = fork();
    if (pid_ == 0) {
      if (FILE* f = std::freopen(output_file.c_str(), "w", stdout)) (void)f;
      dup2(fileno(stdout), STDERR_FILENO);
      exec(argv);
    }
  }
  /// Starts `program` with `args`; its stdout and stderr are captured through pipes.
  ChildProcess(const std::string& program, const std::vector<std::string>& args) {
    int out[2], err[2];
    if (pipe(out) != 0) return;
    if (pipe(err) != 0) {
      ::close(out[0]), ::close(out[1]);
      return;
    }
    std::vector<std::string> argv{program};
    argv.insert(argv.end(), args.begin(), args.end());
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], STDOUT_FILENO);
      dup2(err[1], STDERR_FILENO);
      ::close(out[0]), ::close(out[1]), ::close(err[0]), ::close(err[1]);
      exec(argv);
    }
    ::close(out[1]);
    ::close(err[1]);
    out_ = out[0];
    err_ = err[0];
    fcntl(out_, F_SETFL, O_NONBLOCK);
    fcntl(err_, F_SETFL, O_NONBLOCK);
  }
  ~ChildProcess() {
    stop();
    if (out_ >= 0) ::close(out_);
    if (err_ >= 0) ::close(err_);
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0 || exited_; }
  pid_t pid() const { return pid_; }
  void signal(int sig) {
    if (pid_ > 0) ::kill(pid_, sig);
  }
  /// True while the process has not exited (reaps it if it has).
  bool running() { return pid_ > 0 && !reap(false); }

  /// SIGTERM, then waits up to `grace_s` (SIGKILL after that). Returns the exit status: the exit
  /// code, 128 + the signal if a signal ended it, -1 if it had to be killed or never started.
  int stop(double grace_s = 5.0) {
    if (pid_ <= 0) return status_;
    ::kill(pid_, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
    while (std::chrono::steady_clock::now() < deadline) {
      if (reap(false)) return status_;
      poll_pause();
    }
    ::kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
    exited_ = true;
    status_ = -1;
    drain();
    return status_;
  }
  /// Waits up to `timeout_s` for the process to exit by itself; its exit status (as stop()), or
  /// -2 if it is still running.
  int wait_exit(double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (pid_ > 0) {
      if (reap(false)) break;
      if (std::chrono::steady_clock::now() >= deadline) return -2;
      poll_pause();
    }
    return status_;
  }

  /// Reads whatever captured output is available.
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
  /// Waits until `pred(stdout, stderr)` holds or the deadline passes (captured output only).
  bool wait_for(const std::function<bool(const std::string&, const std::string&)>& pred, double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      drain();
      if (pred(stdout_, stderr_)) return true;
      if (std::chrono::steady_clock::now() > deadline) return false;
      poll_pause();
    }
  }
  const std::string& out() const { return stdout_; }
  const std::string& err() const { return stderr_; }

 private:
  [[noreturn]] static void exec(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  // Polling interval while waiting for a child, not synchronisation.
  static void poll_pause() { std::this_thread::sleep_for(std::chrono::milliseconds(10)); }
  // Collects the exit status if the child has exited (blocking when `block`).
  bool reap(bool block) {
    int st = 0;
    if (waitpid(pid_, &st, block ? 0 : WNOHANG) != pid_) return false;
    pid_ = -1;
    exited_ = true;
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : WIFSIGNALED(st) ? 128 + WTERMSIG(st) : -1;
    drain();
    return true;
  }

  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = -1;
  int out_ = -1, err_ = -1;
  std::string stdout_, stderr_;
};

/// Polls `condition` until it holds or the deadline passes.
inline bool wait_for(const std::function<bool()>& condition, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return condition();
}

struct CommandResult {
  int status = -1;     // exit code, -1 if it did not exit normally
  std::string output;  // stdout and stderr
};

/// Runs a shell command line to completion, capturing its stdout and stderr.
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int st = pclose(pipe);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

/// The whole text of a file ("" if it cannot be read).
inline std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The value of "key=<number>" in the last line of `text` that contains `marker`; -1 if absent.
inline long long counter_value(const std::string& text, const std::string& marker, const std::string& key) {
  const std::size_t line_start = text.rfind(marker);
  if (line_start == std::string::npos) return -1;
  const std::size_t line_end = text.find('\n', line_start);
  const std::string line =
      text.substr(line_start, line_end == std::string::npos ? std::string::npos : line_end - line_start);
  const std::string needle = " " + key + "=";
  const std::size_t k = line.find(needle);
  if (k == std::string::npos) return -1;
  return std::stoll(line.substr(k + needle.size()));
}

}  // namespace botlab::testing
