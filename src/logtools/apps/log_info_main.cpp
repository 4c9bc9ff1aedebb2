// log_info LOG: messages per channel, duration and rate of an LCM log; a truncated log is reported.
#include <spdlog/spdlog.h>

#include <cstdio>

#include "common/cli.hpp"
#include "common/lcm_log.hpp"
#include "common/run_main.hpp"
#include "logtools/log_stats.hpp"

int main(int argc, char** argv) {
  botlab::cli::App app{"log_info: per-channel message counts and rates of an LCM log"};
  std::vector<std::string> logs;
  app.add_option("logs", logs, "LCM log files")->required();
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  botlab::log_to_stderr();
  int status = 0;
  for (const auto& path : logs) {
    try {
      const auto stats = botlab::logtools::scan_log(path);
      std::printf("%s\n%s", path.c_str(), botlab::logtools::format_stats(stats).c_str());
      if (stats.truncated) status = 3;
    } catch (const std::exception& e) {
      spdlog::error("log_info: {}", e.what());
      status = 1;
    }
  }
  return status;
}
