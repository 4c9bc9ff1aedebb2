#include "planning/astar_cases.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace botlab::planning {

std::vector<AStarCase> parse_astar_cases(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  long count = -1;
  std::vector<AStarCase> cases;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string first;
    if (!(ls >> first)) {
      continue;
    }
    if (count < 0) {
      char* end = nullptr;
      count = std::strtol(first.c_str(), &end, 10);
      std::string extra;
      if (end == first.c_str() || *end != '\0' || count < 0 || count > 100000 || (ls >> extra)) {
        throw std::runtime_error(fmt::format("{}:{}: expected a case count, got '{}'", source, line_no, line));
      }
      continue;
    }
    if (static_cast<long>(cases.size()) >= count) {
      break;
    }
    std::istringstream fs(line);
    double v[5];
    for (double& x : v) {
      if (!(fs >> x) || !std::isfinite(x)) {
        throw std::runtime_error(fmt::format("{}:{}: expected 'start_x start_y goal_x goal_y should_exist', got '{}'",
                                             source, line_no, line));
      }
    }
    if (v[4] != 0.0 && v[4] != 1.0) {
      throw std::runtime_error(fmt::format("{}:{}: should_exist must be 0 or 1, got '{}'", source, line_no, line));
    }
    cases.push_back(AStarCase{{v[0], v[1], 0.0}, {v[2], v[3], 0.0}, v[4] == 1.0});
  }
  if (count < 0) {
    throw std::runtime_error(fmt::format("{}: empty (no case count)", source));
  }
  if (static_cast<long>(cases.size()) != count) {
    throw std::runtime_error(fmt::format("{}: {} cases announced, {} found", source, count, cases.size()));
  }
  return cases;
}

std::vector<AStarCase> load_astar_cases(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(fmt::format("{}: cannot open", path));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_astar_cases(ss.str(), path);
}

bool path_is_safe(const std::vector<Pose2D>& path, const OccupancyGrid& map, double robot_radius, std::string* why) {
  const double mpc = map.meters_per_cell();
  const int r = static_cast<int>(std::ceil(robot_radius / mpc));
  const auto cell_safe = [&](Cell c) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::sqrt(dx * dx + dy * dy) * mpc > robot_radius) {
          continue;
        }
        if (map.in_bounds(c.x + dx, c.y + dy) && map(c.x + dx, c.y + dy) > 0) {
          return false;
        }
      }
    }
    return true;
  };
  for (size_t i = 0; i < path.size(); ++i) {
    const Pose2D& a = path[i];
    const Pose2D& b = i + 1 < path.size() ? path[i + 1] : path[i];
    const int n = std::max(1, static_cast<int>(std::ceil(distance(a, b) / (0.25 * mpc))));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
      if (!cell_safe(map.world_to_cell(x, y))) {
        if (why) {
          *why = fmt::format("point ({:.3f}, {:.3f}) on segment {} is within {} m of an occupied cell", x, y, i,
                             robot_radius);
        }
        return false;
      }
    }
  }
  return true;
}

AStarCaseResult run_astar_case(AStarPlanner& planner, const OccupancyGrid& map, const AStarCase& c,
                               double robot_radius, int repeats) {
  AStarCaseResult res;
  std::vector<double> times;
  for (int i = 0; i < std::max(1, repeats); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    res.plan = planner.plan(c.start, c.goal);
    const auto t1 = std::chrono::steady_clock::now();
    times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  std::sort(times.begin(), times.end());
  res.micros = times[times.size() / 2];
  const auto& p = res.plan.path;
  if (res.plan.ok()) {
    const Cell goal_cell = map.world_to_cell(c.goal.x, c.goal.y);
    std::string why;
    if (p.size() < 2) {
      res.detail = "path has fewer than 2 poses";
    } else if (!(map.world_to_cell(p.back().x, p.back().y) == goal_cell)) {
      res.detail = fmt::format("path ends at ({:.3f}, {:.3f}), not in the goal cell", p.back().x, p.back().y);
    } else if (!path_is_safe(p, map, robot_radius, &why)) {
      res.detail = why;
    } else {
      res.path_found = true;
    }
  } else {
    res.detail = res.plan.reason;
  }
  res.passed = res.path_found ? c.should_exist : (!res.plan.ok() && !c.should_exist);
  return res;
}

TimingStats timing_stats(std::vector<double> v) {
  TimingStats s;
  s.count = static_cast<int>(v.size());
  if (v.empty()) {
    return s;
  }
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  const size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  double sum = 0;
  for (double x : v) {
    sum += x;
  }
  s.mean = sum / static_cast<double>(n);
  double var = 0;
  for (double x : v) {
    var += (x - s.mean) * (x - s.mean);
  }
  s.stddev = std::sqrt(var / static_cast<double>(n));
  return s;
}

}  // namespace botlab::planning
