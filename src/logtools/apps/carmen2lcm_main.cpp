// carmen2lcm IN OUT.lcm [--truth CORRECTED]: a CARMEN laser log (or the Intel JSON subset) to an
// LCM log with LIDAR, MBOT_ODOMETRY and, from a corrected log, TRUE_POSE.
#include <spdlog/spdlog.h>

#include <cstdio>

#include "common/cli.hpp"
#include "common/run_main.hpp"
#include "logtools/carmen.hpp"

int main(int argc, char** argv) {
  botlab::cli::App app{"carmen2lcm: convert a CARMEN log (FLASER, ODOM) or the Intel JSON subset to an LCM log"};
  std::string in, out, truth_path;
  bool use_odom = false;
  app.add_option("input", in, "CARMEN log (.clf/.log/.gz) or Intel JSON (.json)")->required();
  app.add_option("output", out, "LCM log to write")->required();
  app.add_option("--truth", truth_path, "corrected log (CARMEN or JSON): its poses become TRUE_POSE");
  app.add_flag("--use-odom-lines", use_odom, "also publish ODOM lines as MBOT_ODOMETRY (default: FLASER odometry only)");
  return botlab::run_main(app, argc, argv, "carmen2lcm", [&] {
    auto print_counts = [](const char* what, const botlab::logtools::CarmenLog& log) {
      std::printf("%s: %lld lines, %zu FLASER, %zu ODOM, %lld other, %lld comments, %lld malformed\n", what,
                  static_cast<long long>(log.lines), log.scans.size(), log.odometry.size(),
                  static_cast<long long>(log.other_messages), static_cast<long long>(log.comments),
                  static_cast<long long>(log.malformed_total()));
      for (const auto& [reason, n] : log.malformed) std::printf("  skipped %lld: %s\n", static_cast<long long>(n), reason.c_str());
    };
    const auto log = botlab::logtools::read_carmen_file(in);
    print_counts(in.c_str(), log);
    if (log.scans.empty()) {
      spdlog::error("carmen2lcm: {} has no laser scans", in);
      return 1;
    }
    botlab::logtools::CarmenLog truth;
    if (!truth_path.empty()) {
      truth = botlab::logtools::read_carmen_file(truth_path);
      print_counts(truth_path.c_str(), truth);
    }
    const auto stats = botlab::logtools::write_lcm_log(log, truth_path.empty() ? nullptr : &truth, out, use_odom);
    std::printf("%s: %lld LIDAR, %lld MBOT_ODOMETRY, %lld TRUE_POSE (%lld scans without a corrected pose)\n", out.c_str(),
                static_cast<long long>(stats.lidar), static_cast<long long>(stats.odometry),
                static_cast<long long>(stats.truth), static_cast<long long>(stats.truth_unmatched));
    return 0;
  });
}
