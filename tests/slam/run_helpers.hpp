#pragma once
// Running botlab programs from integration tests: a command's exit status and output, a child
// process that can be stopped, and JSON files written by the programs.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/process_helpers.hpp"

namespace botlab::slam::testing {

inline const std::string kBin = BOTLAB_BIN_DIR;
inline const std::string kRepo = BOTLAB_REPO_DIR;
inline const std::string kData = BOTLAB_DATA_DIR;

struct RunResult {
  int status = -1;
  std::string output;  // stdout and stderr
};

/// Runs a shell command line, capturing its output.
inline RunResult run(const std::string& command) {
  RunResult r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int st = pclose(pipe);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

inline nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, false);
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string temp_dir(const std::string& name) {
  return "/tmp/botlab_slam_test_" + std::to_string(getpid()) + "_" + name;
}

// Child processes and condition polling are shared by every area's integration tests.
using Child = botlab::testing::ChildProcess;
using botlab::testing::wait_for;

}  // namespace botlab::slam::testing
