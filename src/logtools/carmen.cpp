#include "logtools/carmen.hpp"

#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "common/channels.hpp"
#include "common/conversions.hpp"
#include "common/lcm_log.hpp"

namespace botlab::logtools {

int64_t CarmenLog::malformed_total() const {
  int64_t n = 0;
  for (const auto& [k, v] : malformed) n += v;
  return n;
}

namespace {

bool to_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

int64_t seconds_to_us(double s) { return static_cast<int64_t>(std::llround(s * 1e6)); }

void parse_flaser(const std::vector<std::string>& tok, CarmenLog& log) {
  // FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_timestamp host logger_timestamp
  double nd;
  if (tok.size() < 2 || !to_double(tok[1], nd) || nd < 1 || nd > 100000 || nd != std::floor(nd)) {
    ++log.malformed["FLASER: bad beam count"];
    return;
  }
  const auto n = static_cast<size_t>(nd);
  if (tok.size() != 2 + n + 9) {
    ++log.malformed["FLASER: wrong number of fields"];
    return;
  }
  CarmenScan scan;
  scan.ranges.resize(n);
  for (size_t i = 0; i < n; ++i) {
    double r;
    if (!to_double(tok[2 + i], r)) {
      ++log.malformed["FLASER: bad range"];
      return;
    }
    scan.ranges[i] = static_cast<float>(r);
    if (i) scan.signature += ' ';
    scan.signature += std::to_string(std::llround(r * 1000.0));  // mm: "1" and "1.00" agree
  }
  double v[7];
  for (int k = 0; k < 6; ++k) {
    if (!to_double(tok[2 + n + static_cast<size_t>(k)], v[k])) {
      ++log.malformed["FLASER: bad pose"];
      return;
    }
  }
  if (!to_double(tok[2 + n + 6], v[6]) || v[6] < 0) {
    ++log.malformed["FLASER: bad timestamp"];
    return;
  }
  scan.pose = {v[0], v[1], wrap_angle(v[2])};
  scan.odometry = {v[3], v[4], wrap_angle(v[5])};
  scan.utime = seconds_to_us(v[6]);
  log.scans.push_back(std::move(scan));
}

void parse_odom(const std::vector<std::string>& tok, CarmenLog& log) {
  // ODOM x y theta tv rv accel ipc_timestamp host logger_timestamp
  if (tok.size() != 10) {
    ++log.malformed["ODOM: wrong number of fields"];
    return;
  }
  double v[7];
  for (int k = 0; k < 7; ++k) {
    if (!to_double(tok[1 + static_cast<size_t>(k)], v[k])) {
      ++log.malformed["ODOM: bad number"];
      return;
    }
  }
  log.odometry.push_back({seconds_to_us(v[6]), {v[0], v[1], wrap_angle(v[2])}});
}

}  // namespace

CarmenLog parse_carmen(const std::string& text) {
  CarmenLog log;
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> tok;
  while (std::getline(in, line)) {
    ++log.lines;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (line[line.find_first_not_of(" \t")] == '#') {
      ++log.comments;
      continue;
    }
    tok.clear();
    std::istringstream ls(line);
    std::string t;
    while (ls >> t) tok.push_back(t);
    if (tok[0] == "FLASER") {
      parse_flaser(tok, log);
    } else if (tok[0] == "ODOM") {
      parse_odom(tok, log);
    } else if (std::all_of(tok[0].begin(), tok[0].end(), [](char c) { return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'; })) {
      ++log.other_messages;
    } else {
      ++log.malformed["unknown line"];
    }
  }
  return log;
}

CarmenLog parse_intel_json(const std::string& text) {
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded()) throw std::runtime_error("not valid JSON");
  if (!doc.is_object() || !doc.contains("map") || !doc["map"].is_object()) {
    throw std::runtime_error("JSON has no \"map\" object");
  }
  CarmenLog log;
  for (const auto& [key, entry] : doc["map"].items()) {
    ++log.lines;
    double t;
    if (!to_double(key, t) || t < 0) {
      ++log.malformed["JSON: bad timestamp key"];
      continue;
    }
    if (!entry.is_object() || !entry.contains("range") || !entry["range"].is_array() || !entry.contains("x") ||
        !entry.contains("y") || !entry.contains("theta") || !entry["x"].is_number() || !entry["y"].is_number() ||
        !entry["theta"].is_number() || entry["range"].empty()) {
      ++log.malformed["JSON: missing fields"];
      continue;
    }
    CarmenScan scan;
    bool ok = true;
    for (const auto& r : entry["range"]) {
      if (!r.is_number() || !std::isfinite(r.get<double>())) {
        ok = false;
        break;
      }
      scan.ranges.push_back(static_cast<float>(r.get<double>()));
      if (scan.ranges.size() > 1) scan.signature += ' ';
      scan.signature += std::to_string(std::llround(r.get<double>() * 1000.0));
    }
    if (!ok) {
      ++log.malformed["JSON: bad range"];
      continue;
    }
    scan.pose = {entry["x"].get<double>(), entry["y"].get<double>(), wrap_angle(entry["theta"].get<double>())};
    if (!std::isfinite(scan.pose.x) || !std::isfinite(scan.pose.y) || !std::isfinite(scan.pose.theta)) {
      ++log.malformed["JSON: bad pose"];
      continue;
    }
    scan.odometry = scan.pose;
    scan.utime = seconds_to_us(t);
    log.scans.push_back(std::move(scan));
  }
  std::sort(log.scans.begin(), log.scans.end(), [](const CarmenScan& a, const CarmenScan& b) { return a.utime < b.utime; });
  return log;
}

namespace {
std::string read_all(const std::string& path) {
  const bool gz = path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
  if (!gz) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read '" + path + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  {
    std::ifstream probe(path);
    if (!probe) throw std::runtime_error("cannot read '" + path + "'");
  }
  std::string quoted = "'";
  for (char c : path) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  quoted += "'";
  FILE* pipe = popen(("gzip -dc -- " + quoted + " 2>/dev/null").c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run gzip for '" + path + "'");
  std::string out;
  char buf[65536];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = pclose(pipe);
  if (status != 0 && out.empty()) throw std::runtime_error("'" + path + "' is not a readable gzip file");
  return out;
}
}  // namespace

CarmenLog read_carmen_file(const std::string& path) {
  const std::string text = read_all(path);
  const bool gz = path.ends_with(".gz");
  const std::string name = gz ? path.substr(0, path.size() - 3) : path;
  const bool json = name.size() > 5 && name.ends_with(".json");
  if (json) {
    try {
      return parse_intel_json(text);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("'" + path + "': " + e.what());
    }
  }
  return parse_carmen(text);
}

std::vector<float> beam_angles(size_t n) {
  std::vector<float> out(n);
  if (n == 0) return out;
  const double step = n % 2 == 1 ? (n > 1 ? std::numbers::pi / static_cast<double>(n - 1) : 0.0)
                                 : std::numbers::pi / static_cast<double>(n);
  for (size_t i = 0; i < n; ++i) out[i] = static_cast<float>(-std::numbers::pi / 2 + step * static_cast<double>(i));
  return out;
}

ConversionStats write_lcm_log(const CarmenLog& log, const CarmenLog* truth, const std::string& path, bool use_odom_lines) {
  struct Out {
    int64_t utime;
    int order;
    const char* channel;
    std::vector<uint8_t> data;
  };
  std::vector<Out> events;
  ConversionStats stats;
  // Truth lookup: by time, then by identical ranges (consumed in order).
  std::unordered_map<int64_t, Pose2D> truth_by_time;
  std::unordered_map<std::string, std::deque<Pose2D>> truth_by_ranges;
  if (truth != nullptr) {
    for (const CarmenScan& s : truth->scans) {
      truth_by_time.emplace(s.utime, s.pose);
      truth_by_ranges[s.signature].push_back(s.pose);
    }
  }
  std::vector<int64_t> truth_times;
  for (const auto& [t, p] : truth_by_time) truth_times.push_back(t);
  std::sort(truth_times.begin(), truth_times.end());
  auto find_truth = [&](const CarmenScan& s, Pose2D& out) {
    auto it = std::lower_bound(truth_times.begin(), truth_times.end(), s.utime - 1000);
    if (it != truth_times.end() && std::llabs(*it - s.utime) <= 1000) {
      out = truth_by_time[*it];
      return true;
    }
    if (s.signature.empty()) return false;
    auto q = truth_by_ranges.find(s.signature);
    if (q == truth_by_ranges.end() || q->second.empty()) return false;
    out = q->second.front();
    q->second.pop_front();
    return true;
  };
  for (const CarmenScan& s : log.scans) {
    mbot_lcm_msgs::lidar_t lidar;
    lidar.utime = s.utime;
    lidar.num_ranges = static_cast<int32_t>(s.ranges.size());
    lidar.ranges = s.ranges;
    lidar.thetas = beam_angles(s.ranges.size());
    lidar.times.assign(s.ranges.size(), s.utime);
    lidar.intensities.assign(s.ranges.size(), 0.0f);
    events.push_back({s.utime, 0, channels::kOdometry, encode_message(to_lcm(s.odometry, s.utime))});
    events.push_back({s.utime, 1, channels::kLidar, encode_message(lidar)});
    ++stats.odometry;
    ++stats.lidar;
    if (truth != nullptr) {
      Pose2D p;
      if (find_truth(s, p)) {
        events.push_back({s.utime, 2, channels::kTruePose, encode_message(to_lcm(p, s.utime))});
        ++stats.truth;
      } else {
        ++stats.truth_unmatched;
      }
    }
  }
  if (use_odom_lines) {
    for (const CarmenOdom& o : log.odometry) {
      events.push_back({o.utime, -1, channels::kOdometry, encode_message(to_lcm(o.pose, o.utime))});
      ++stats.odometry;
    }
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const Out& a, const Out& b) { return a.utime != b.utime ? a.utime < b.utime : a.order < b.order; });
  LogWriter writer(path);
  for (const Out& e : events) writer.write(e.utime, e.channel, e.data.data(), static_cast<int64_t>(e.data.size()));
  return stats;
}

}  // namespace botlab::logtools
