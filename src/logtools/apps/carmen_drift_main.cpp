// carmen_drift CORRECTED OUT.lcm [--seed N] [noise options]: a corrected CARMEN log (or the
// Intel JSON subset) to an LCM log whose MBOT_ODOMETRY drifts (DriftModel) and whose TRUE_POSE
// is the corrected pose, to measure SLAM against exact poses with bad odometry.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <deque>
#include <numbers>
#include <unordered_map>

#include "common/cli.hpp"
#include "common/run_main.hpp"
#include "logtools/carmen.hpp"
#include "logtools/odometry_drift.hpp"

int main(int argc, char** argv) {
  botlab::cli::App app{"carmen_drift: a corrected CARMEN log to an LCM log with drifting odometry and TRUE_POSE"};
  std::string in, out, times_from;
  botlab::logtools::DriftModel model;
  double heading_noise_deg = 2.5, heading_bias_deg = 0.25;
  app.add_option("input", in, "corrected CARMEN log (.log/.clf/.gz) or Intel JSON (.json)")->required();
  app.add_option("output", out, "LCM log to write")->required();
  app.add_option("--seed", model.seed, "noise seed");
  app.add_option("--times-from", times_from,
                 "take each scan's time from the scan with the same ranges in this log (for corrected logs "
                 "whose own times are rounded, e.g. csail.corrected.log against mit-csail.clf)");
  app.add_option("--translation-noise", model.translation_noise, "translation std dev per step, share of the step");
  app.add_option("--scale-bias", model.scale_bias, "translation scale bias (share)");
  app.add_option("--heading-noise", heading_noise_deg, "heading std dev per metre of a step (deg/m)");
  app.add_option("--heading-bias", heading_bias_deg, "heading bias (deg/m)");
  return botlab::run_main(app, argc, argv, "carmen_drift", [&] {
    model.heading_noise = heading_noise_deg * std::numbers::pi / 180.0;
    model.heading_bias = heading_bias_deg * std::numbers::pi / 180.0;
    const auto truth = botlab::logtools::read_carmen_file(in);
    if (truth.scans.empty()) {
      spdlog::error("carmen_drift: {} has no laser scans", in);
      return 1;
    }
    auto log = truth;
    if (!times_from.empty()) {
      const auto timed = botlab::logtools::read_carmen_file(times_from);
      std::unordered_map<std::string, std::deque<int64_t>> by_ranges;
      for (const auto& s : timed.scans) by_ranges[s.signature].push_back(s.utime);
      std::vector<botlab::logtools::CarmenScan> kept;
      for (auto& s : log.scans) {
        auto it = by_ranges.find(s.signature);
        if (it == by_ranges.end() || it->second.empty()) continue;
        s.utime = it->second.front();
        it->second.pop_front();
        if (!kept.empty() && s.utime <= kept.back().utime) continue;
        kept.push_back(s);
      }
      std::printf("%s: %zu of %zu scans timed from %s\n", in.c_str(), kept.size(), log.scans.size(), times_from.c_str());
      log.scans = std::move(kept);
    }
    std::vector<botlab::Pose2D> poses;
    for (const auto& s : log.scans) poses.push_back(s.pose);
    const auto odom = botlab::logtools::drift_odometry(poses, model);
    for (size_t i = 0; i < log.scans.size(); ++i) log.scans[i].odometry = odom[i];
    log.odometry.clear();
    const auto stats = botlab::logtools::write_lcm_log(log, &log, out, false);  // pose fields: the corrected poses
    std::printf("%s: %lld LIDAR, %lld MBOT_ODOMETRY (drifting, seed %llu), %lld TRUE_POSE\n", out.c_str(),
                static_cast<long long>(stats.lidar), static_cast<long long>(stats.odometry),
                static_cast<unsigned long long>(model.seed), static_cast<long long>(stats.truth));
    return 0;
  });
}
