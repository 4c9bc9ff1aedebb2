#pragma once
// What the SLAM integration tests share: paths, and reading the files the programs write.
// Processes and commands: support/process_helpers.hpp.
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

// Processes, commands and condition polling are shared by every area's integration tests.
using Child = botlab::testing::ChildProcess;
using botlab::testing::CommandResult;
using botlab::testing::run_command;
using botlab::testing::wait_for;

}  // namespace botlab::slam::testing
