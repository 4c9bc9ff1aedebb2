// astar_bench --map X.map --scen X.scen: Moving AI benchmark mode (uniform cost, octile moves, no
// corner cutting). Prints a line per problem (id, length found, optimal length, nodes expanded,
// us) and a summary. Exits 1 if a problem is not solved optimally (relative error >= 1e-6), 2 on
// a malformed file.
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "common/cli.hpp"
#include "common/run_main.hpp"
#include "planning/movingai.hpp"

using namespace botlab::planning;

int main(int argc, char** argv) {
  botlab::cli::App app{"Moving AI grid benchmark: optimality and speed of the A* core"};
  std::string map_path, scen_path;
  bool quiet = false;
  int repeat = 1;
  app.add_option("--map", map_path, "Moving AI .map file")->required();
  app.add_option("--scen", scen_path, "Moving AI .scen file")->required();
  app.add_flag("-q,--quiet", quiet, "print only the summary");
  bool jps = false;
  app.add_flag("--jps", jps, "jump point search instead of A* (same optimal lengths)");
  app.add_option("--repeat", repeat, "solve every problem this many times (timing: the fastest)")
      ->check(botlab::cli::PositiveNumber);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  botlab::log_to_stderr();
  MovingAiMap map;
  std::vector<MovingAiProblem> problems;
  try {
    map = load_movingai_map(map_path);
    problems = load_movingai_scenario(scen_path);
  } catch (const MovingAiError& e) {
    spdlog::error("astar_bench: {}", e.what());
    return 2;
  }
  MovingAiSolver solver(map, jps ? MovingAiAlgorithm::kJumpPoint : MovingAiAlgorithm::kAStar);
  int optimal = 0, wrong = 0;
  int64_t expansions = 0;
  double micros = 0.0, worst_rel = 0.0;
  if (!quiet) {
    std::printf("id\tlength\toptimal\texpanded\tus\n");
  }
  for (const MovingAiProblem& p : problems) {
    MovingAiSolution best;
    try {
      for (int r = 0; r < repeat; ++r) {
        MovingAiSolution s = solver.solve(p);
        if (r == 0 || s.micros < best.micros) {
          best = s;
        }
      }
    } catch (const MovingAiError& e) {
      spdlog::error("astar_bench: {}: {}", scen_path, e.what());
      return 2;
    }
    double rel = 0.0;
    const bool ok = is_optimal(p, best, &rel);
    optimal += ok ? 1 : 0;
    wrong += ok ? 0 : 1;
    worst_rel = std::max(worst_rel, rel);
    expansions += best.expansions;
    micros += best.micros;
    if (!quiet || !ok) {
      std::printf("%d\t%.8f\t%.8f\t%lld\t%.1f%s\n", p.id, best.found ? best.length : -1.0, p.optimal_length,
                  static_cast<long long>(best.expansions), best.micros, ok ? "" : "\tNOT OPTIMAL");
    }
  }
  std::printf("summary: %s: %d problems, %d optimal, %d not, max relative error %.3g (vs the printed lengths), %lld expansions in %.1f ms, "
              "%.2f M expansions/s, %.1f us/problem\n",
              map_path.c_str(), static_cast<int>(problems.size()), optimal, wrong, worst_rel,
              static_cast<long long>(expansions), micros / 1000.0, micros > 0 ? expansions / micros : 0.0,
              problems.empty() ? 0.0 : micros / static_cast<double>(problems.size()));
  return wrong == 0 ? 0 : 1;
}
