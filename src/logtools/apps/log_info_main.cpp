// log_info LOG: messages per channel, duration and rate of an LCM log; a truncated log is reported.
#include "common/cli.hpp"

#include <cstdio>

#include "common/lcm_log.hpp"
#include "logtools/log_stats.hpp"

int main(int argc, char** argv) {
  botlab::cli::App app{"log_info: per-channel message counts and rates of an LCM log"};
  std::vector<std::string> logs;
  app.add_option("logs", logs, "LCM log files")->required();
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  int status = 0;
  for (const auto& path : logs) {
    try {
      const auto stats = botlab::logtools::scan_log(path);
      std::printf("%s\n%s", path.c_str(), botlab::logtools::format_stats(stats).c_str());
      if (stats.truncated) status = 3;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "log_info: %s\n", e.what());
      status = 1;
    }
  }
  return status;
}
