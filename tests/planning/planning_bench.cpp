// Planning benchmarks: the botlab A* cases (us per query, nodes expanded per second) and the
// Moving AI maps (all problems of each scenario, per query).
#include <benchmark/benchmark.h>

#include "common/map_file.hpp"
#include "planning/astar.hpp"
#include "planning/astar_cases.hpp"
#include "planning/movingai.hpp"
#include "planning/obstacle_distance_grid.hpp"

using namespace botlab;
using namespace botlab::planning;

namespace {
const std::string kData = BOTLAB_DATA_DIR;

void BM_BotlabCases(benchmark::State& state, const std::string& name) {
  const OccupancyGrid map = load_map_file(kData + "/botlab_astar/" + name + ".map");
  const auto cases = load_astar_cases(kData + "/botlab_astar/" + name + "_poses.txt");
  AStarPlanner planner;
  planner.set_map(map);
  int64_t expansions = 0, queries = 0;
  for (auto _ : state) {
    for (const AStarCase& c : cases) {
      const PlanResult r = planner.plan(c.start, c.goal);
      benchmark::DoNotOptimize(r.cost);
      expansions += r.expansions;
      ++queries;
    }
  }
  state.counters["time_per_query"] =
      benchmark::Counter(static_cast<double>(queries), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["expansions_per_s"] = benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
}

void BM_DistanceGrid(benchmark::State& state, const std::string& name) {
  const OccupancyGrid map = load_map_file(kData + "/botlab_astar/" + name + ".map");
  ObstacleDistanceGrid grid;
  for (auto _ : state) {
    grid.build(map, true);
    benchmark::DoNotOptimize(grid.distances().data());
  }
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(map.num_cells()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_MovingAi(benchmark::State& state, const std::string& map_name, const std::string& scen_name) {
  const MovingAiMap map = load_movingai_map(kData + "/movingai/" + map_name);
  auto problems = load_movingai_scenario(kData + "/movingai/" + scen_name);
  if (state.range(0) > 0 && static_cast<size_t>(state.range(0)) < problems.size()) {
    // The hardest problems are last; keep an even spread of the buckets.
    std::vector<MovingAiProblem> picked;
    const size_t stride = problems.size() / static_cast<size_t>(state.range(0));
    for (size_t i = 0; i < problems.size(); i += stride) picked.push_back(problems[i]);
    problems = picked;
  }
  MovingAiSolver solver(map);
  int64_t expansions = 0, queries = 0;
  for (auto _ : state) {
    for (const MovingAiProblem& p : problems) {
      const MovingAiSolution s = solver.solve(p);
      benchmark::DoNotOptimize(s.length);
      expansions += s.expansions;
      ++queries;
    }
  }
  state.counters["time_per_query"] =
      benchmark::Counter(static_cast<double>(queries), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["expansions_per_s"] = benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
}
}  // namespace

BENCHMARK_CAPTURE(BM_BotlabCases, convex, std::string("convex"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BotlabCases, empty, std::string("empty"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BotlabCases, filled, std::string("filled"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BotlabCases, maze, std::string("maze"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BotlabCases, narrow, std::string("narrow"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BotlabCases, wide, std::string("wide"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DistanceGrid, narrow_300x300, std::string("narrow"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MovingAi, maze_32_32_2, std::string("maze-32-32-2.map"), std::string("maze-32-32-2-random-1.scen"))->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MovingAi, room_32_32_4, std::string("room-32-32-4.map"), std::string("room-32-32-4-random-1.scen"))->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MovingAi, random_32_32_20, std::string("random-32-32-20.map"), std::string("random-32-32-20-random-1.scen"))->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MovingAi, maze_128_128_1, std::string("maze-128-128-1.map"), std::string("maze-128-128-1-random-1.scen"))->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MovingAi, Berlin_1_256, std::string("Berlin_1_256.map"), std::string("Berlin_1_256-random-1.scen"))->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MovingAi, den312d, std::string("den312d.map"), std::string("den312d-random-1.scen"))->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MovingAi, rmtst01, std::string("rmtst01.map"), std::string("rmtst01.map.scen"))->Arg(0)->Unit(benchmark::kMillisecond);
// AcrosstheCape: 2940 problems take ~40 s; benchmark an even spread of 147 of them.
BENCHMARK_CAPTURE(BM_MovingAi, AcrosstheCape_sample, std::string("AcrosstheCape.map"), std::string("AcrosstheCape.map.scen"))->Arg(147)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
