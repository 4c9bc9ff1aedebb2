#pragma once
// Moving AI Lab grid benchmarks (Sturtevant 2012): the .map and .scen formats and the benchmark
// rules (8-connected, diagonal sqrt(2), no corner cutting, uniform cost, no safety term).
// Parsing errors throw MovingAiError naming the file, the line and the problem.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "planning/grid_search.hpp"
#include "planning/jump_point_search.hpp"

namespace botlab::planning {

class MovingAiError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MovingAiMap {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> passable;  // y*width + x, row 0 = first row of the file
  bool is_passable(int x, int y) const {
    return x >= 0 && y >= 0 && x < width && y < height && passable[static_cast<size_t>(y) * width + x] != 0;
  }
};

struct MovingAiProblem {
  int id = 0;  // 0-based line number among the problems
  int bucket = 0;
  std::string map_name;
  int map_width = 0, map_height = 0;
  int start_x = 0, start_y = 0, goal_x = 0, goal_y = 0;
  double optimal_length = 0.0;
};

struct MovingAiSolution;
/// Is the solution optimal for the problem? Length within relative error 1e-6 of the optimal
/// length, or equal to it as printed in the file: older scenario files (AcrosstheCape.map.scen,
/// rmtst01.map.scen) print lengths with 6 significant digits ("%g"), so there the found length must
/// lie within one unit of the 6th significant digit. In those older files, length 0 with start != goal marks a
/// problem without a path: the solution must then be "not found".
bool is_optimal(const MovingAiProblem& problem, const MovingAiSolution& solution, double* relative_error = nullptr);

MovingAiMap parse_movingai_map(const std::string& text, const std::string& source = "<map>");
MovingAiMap load_movingai_map(const std::string& path);
std::vector<MovingAiProblem> parse_movingai_scenario(const std::string& text, const std::string& source = "<scen>");
std::vector<MovingAiProblem> load_movingai_scenario(const std::string& path);

struct MovingAiSolution {
  bool found = false;
  double length = 0.0;
  int64_t expansions = 0;
  double micros = 0.0;
};

enum class MovingAiAlgorithm { kAStar, kJumpPoint };

/// Solves problems on one map with the benchmark rules: A* with the octile heuristic, or jump
/// point search (same lengths, fewer expansions). Problems whose start or goal is outside the map
/// or blocked come out "not found".
class MovingAiSolver {
 public:
  explicit MovingAiSolver(const MovingAiMap& map, MovingAiAlgorithm algorithm = MovingAiAlgorithm::kAStar);
  MovingAiSolution solve(int start_x, int start_y, int goal_x, int goal_y);
  /// Throws MovingAiError if the problem's map size disagrees with the map.
  MovingAiSolution solve(const MovingAiProblem& problem);

 private:
  int width_, height_;
  MovingAiAlgorithm algorithm_;
  GridSearch search_;
  JumpPointSearch jps_;
};

}  // namespace botlab::planning
