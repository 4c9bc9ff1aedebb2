#include "planning/movingai.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "common/regular_file.hpp"


namespace botlab::planning {

namespace {

std::string read_file(const std::string& path) {
  // Regular files only (a device or FIFO would hang the reader), of a bounded size.
  constexpr int64_t kMaxFileBytes = int64_t{1} << 30;
  try {
    return read_regular_file(path, kMaxFileBytes);
  } catch (const FileError& e) {
    throw MovingAiError(e.what());
  }
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    lines.push_back(line);
  }
  return lines;
}

bool parse_int(const std::string& s, int& out) {
  const char* b = s.data();
  const char* e = b + s.size();
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e;
}

bool parse_double(const std::string& s, double& out) {
  const char* b = s.data();
  const char* e = b + s.size();
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e && std::isfinite(out);
}

}  // namespace

MovingAiMap parse_movingai_map(const std::string& text, const std::string& source) {
  const std::vector<std::string> lines = split_lines(text);
  MovingAiMap map;
  size_t i = 0;
  bool have_type = false;
  int width = -1, height = -1;
  for (; i < lines.size(); ++i) {
    std::istringstream ls(lines[i]);
    std::string key, value, extra;
    ls >> key;
    if (key.empty()) {
      continue;
    }
    if (key == "map") {
      ++i;
      break;
    }
    ls >> value;
    if (ls >> extra) {
      throw MovingAiError(fmt::format("{}:{}: unexpected '{}' after '{} {}'", source, i + 1, extra, key, value));
    }
    if (key == "type") {
      if (value != "octile") {
        throw MovingAiError(fmt::format("{}:{}: type '{}' is not 'octile'", source, i + 1, value));
      }
      have_type = true;
    } else if (key == "height" || key == "width") {
      int v = 0;
      if (!parse_int(value, v) || v <= 0 || v > 1 << 15) {
        throw MovingAiError(fmt::format("{}:{}: {} '{}' is not a positive size", source, i + 1, key, value));
      }
      (key == "height" ? height : width) = v;
    } else {
      throw MovingAiError(fmt::format("{}:{}: unknown header line '{}'", source, i + 1, lines[i]));
    }
  }
  if (!have_type || width < 0 || height < 0) {
    throw MovingAiError(fmt::format("{}: header needs 'type octile', 'height', 'width' and 'map'", source));
  }
  if (i > lines.size() || lines.size() - i < static_cast<size_t>(height)) {
    throw MovingAiError(fmt::format("{}: expected {} map rows, found {}", source, height,
                                    i > lines.size() ? 0 : lines.size() - i));
  }
  map.width = width;
  map.height = height;
  map.passable.assign(static_cast<size_t>(width) * static_cast<size_t>(height), 0);
  for (int y = 0; y < height; ++y) {
    const std::string& row = lines[i + static_cast<size_t>(y)];
    if (static_cast<int>(row.size()) != width) {
      throw MovingAiError(fmt::format("{}:{}: row {} has {} characters, expected {}", source, i + y + 1, y,
                                      row.size(), width));
    }
    for (int x = 0; x < width; ++x) {
      const char c = row[static_cast<size_t>(x)];
      map.passable[static_cast<size_t>(y) * width + x] = (c == '.' || c == 'G' || c == 'S') ? 1 : 0;
    }
  }
  for (size_t k = i + static_cast<size_t>(height); k < lines.size(); ++k) {
    if (lines[k].find_first_not_of(" \t") != std::string::npos) {
      throw MovingAiError(fmt::format("{}:{}: text after the {} map rows", source, k + 1, height));
    }
  }
  return map;
}

MovingAiMap load_movingai_map(const std::string& path) { return parse_movingai_map(read_file(path), path); }

std::vector<MovingAiProblem> parse_movingai_scenario(const std::string& text, const std::string& source) {
  const std::vector<std::string> lines = split_lines(text);
  std::vector<MovingAiProblem> problems;
  bool have_version = false;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.find_first_not_of(" \t") == std::string::npos) {
      continue;
    }
    if (!have_version) {
      std::istringstream ls(line);
      std::string key, value;
      ls >> key >> value;
      if (key != "version") {
        throw MovingAiError(fmt::format("{}:{}: expected a 'version' line first", source, i + 1));
      }
      have_version = true;
      continue;
    }
    // Fields are tab separated (the map name never contains a tab); accept spaces too.
    std::vector<std::string> f;
    std::istringstream ls(line);
    std::string tok;
    while (ls >> tok) {
      f.push_back(tok);
    }
    if (f.size() != 9) {
      throw MovingAiError(fmt::format("{}:{}: expected 9 fields, found {}", source, i + 1, f.size()));
    }
    MovingAiProblem p;
    p.id = static_cast<int>(problems.size());
    p.map_name = f[1];
    if (!parse_int(f[0], p.bucket) || !parse_int(f[2], p.map_width) || !parse_int(f[3], p.map_height) ||
        !parse_int(f[4], p.start_x) || !parse_int(f[5], p.start_y) || !parse_int(f[6], p.goal_x) ||
        !parse_int(f[7], p.goal_y) || !parse_double(f[8], p.optimal_length)) {
      throw MovingAiError(fmt::format("{}:{}: a field is not a number: '{}'", source, i + 1, line));
    }
    if (p.map_width <= 0 || p.map_height <= 0 || p.optimal_length < 0.0) {
      throw MovingAiError(fmt::format("{}:{}: invalid size or length: '{}'", source, i + 1, line));
    }
    problems.push_back(p);
  }
  if (!have_version) {
    throw MovingAiError(fmt::format("{}: empty scenario (no 'version' line)", source));
  }
  return problems;
}

std::vector<MovingAiProblem> load_movingai_scenario(const std::string& path) {
  return parse_movingai_scenario(read_file(path), path);
}

bool is_optimal(const MovingAiProblem& p, const MovingAiSolution& s, double* relative_error) {
  const bool unreachable = p.optimal_length == 0.0 && (p.start_x != p.goal_x || p.start_y != p.goal_y);
  if (unreachable || !s.found) {
    if (relative_error) {
      *relative_error = unreachable == !s.found ? 0.0 : std::numeric_limits<double>::infinity();
    }
    return unreachable && !s.found;
  }
  const double err = std::abs(s.length - p.optimal_length);
  const double rel = p.optimal_length > 0.0 ? err / p.optimal_length : err;
  if (relative_error) {
    *relative_error = rel;
  }
  if (rel < 1e-6) {
    return true;
  }
  // 6 significant digits: accept one unit in the last one (the generator's own sums differ from
  // exact a + b*sqrt(2) by a little, e.g. 413.7645 printed as 413.764).
  const double unit = std::pow(10.0, std::floor(std::log10(p.optimal_length)) - 5.0);
  return err <= unit * (1.0 + 1e-9);
}

MovingAiSolver::MovingAiSolver(const MovingAiMap& map, MovingAiAlgorithm algorithm)
    : width_(map.width), height_(map.height), algorithm_(algorithm) {
  if (algorithm_ == MovingAiAlgorithm::kJumpPoint) {
    jps_.set_grid(map.width, map.height, map.passable);
  } else {
    search_.set_grid(map.width, map.height, map.passable, nullptr);
  }
}

MovingAiSolution MovingAiSolver::solve(int start_x, int start_y, int goal_x, int goal_y) {
  MovingAiSolution s;
  const auto t_start = std::chrono::steady_clock::now();
  if (algorithm_ == MovingAiAlgorithm::kJumpPoint) {
    const JumpPointResult r = jps_.search(start_x, start_y, goal_x, goal_y);
    s.micros = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t_start).count();
    s.found = r.found;
    s.length = r.length;
    s.expansions = r.expansions;
    return s;
  }
  GridSearchResult r = search_.search(start_x, start_y, goal_x, goal_y, Heuristic::kOctile);
  const auto t_end = std::chrono::steady_clock::now();
  s.micros = std::chrono::duration<double, std::micro>(t_end - t_start).count();
  s.found = r.found;
  s.length = r.cost;
  s.expansions = r.expansions;
  return s;
}

MovingAiSolution MovingAiSolver::solve(const MovingAiProblem& p) {
  if (p.map_width != width_ || p.map_height != height_) {
    throw MovingAiError(fmt::format("problem {}: map size {}x{} does not match the map's {}x{}", p.id, p.map_width,
                                    p.map_height, width_, height_));
  }
  return solve(p.start_x, p.start_y, p.goal_x, p.goal_y);
}

}  // namespace botlab::planning
