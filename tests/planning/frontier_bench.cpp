// Frontier search on 800 x 800 grids (0.05 m, 40 m x 40 m): a 10 m x 8 m explored maze (what SLAM
// holds mid-exploration), a 35 m x 35 m explored room with one long frontier, and the same room
// with 100 and about a thousand separate frontier clusters (unknown gaps in its walls). Counters: clusters found, and grid cells per second.
#include <benchmark/benchmark.h>

#include "planning/astar.hpp"
#include "planning/frontiers.hpp"

using namespace botlab;
using namespace botlab::planning;

namespace {

constexpr int kSize = 800;

// Unknown everywhere; a free square room of side `room` cells in the middle.
OccupancyGrid open_room(int room) {
  OccupancyGrid g(kSize, kSize, 0.05, -20.0, -20.0, 0);
  const int lo = (kSize - room) / 2;
  for (int y = lo; y < lo + room; ++y) {
    for (int x = lo; x < lo + room; ++x) g(x, y) = -100;
  }
  return g;
}

// The room walled in, with a one-cell unknown gap every `spacing` cells along the wall: each gap
// is its own cluster.
OccupancyGrid walled_room_with_gaps(int room, int spacing) {
  OccupancyGrid g = open_room(room);
  const int lo = (kSize - room) / 2 - 1, hi = lo + room + 1;
  for (int i = lo; i <= hi; ++i) {
    const int8_t v = ((i - lo) % spacing == spacing / 2) ? 0 : 100;
    g(i, lo) = v;
    g(i, hi) = v;
    g(lo, i) = v;
    g(hi, i) = v;
  }
  return g;
}

// What SLAM holds midway through exploring a maze: a 10 m x 8 m explored area with walls every
// 1 m (corridors with doorways), inside the 40 m x 40 m grid; the rest unknown.
OccupancyGrid explored_maze() {
  OccupancyGrid g(kSize, kSize, 0.05, -20.0, -20.0, 0);
  const int x0 = 300, y0 = 320, w = 200, h = 160;
  for (int y = y0; y < y0 + h; ++y) {
    for (int x = x0; x < x0 + w; ++x) {
      const bool wall = ((x - x0) % 20 == 0 && (y - y0) % 40 > 8) || ((y - y0) % 20 == 0 && (x - x0) % 60 > 10);
      g(x, y) = wall ? 100 : -100;
    }
  }
  return g;
}

void run(benchmark::State& state, const OccupancyGrid& map) {
  AStarPlanner planner;
  planner.set_map(map);
  const Pose2D robot{0.0, 0.0, 0.0};
  size_t clusters = 0;
  for (auto _ : state) {
    const std::vector<Frontier> fs = find_frontiers(map, planner, robot);
    clusters = fs.size();
    benchmark::DoNotOptimize(fs.data());
  }
  state.counters["clusters"] = static_cast<double>(clusters);
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(map.num_cells()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_FrontiersExploredMaze(benchmark::State& state) { run(state, explored_maze()); }
void BM_FrontiersOpenRoom(benchmark::State& state) { run(state, open_room(700)); }
void BM_FrontiersThousandClusters(benchmark::State& state) { run(state, walled_room_with_gaps(700, 3)); }
void BM_FrontiersHundredClusters(benchmark::State& state) { run(state, walled_room_with_gaps(700, 28)); }

}  // namespace

BENCHMARK(BM_FrontiersExploredMaze)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrontiersOpenRoom)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrontiersHundredClusters)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrontiersThousandClusters)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
