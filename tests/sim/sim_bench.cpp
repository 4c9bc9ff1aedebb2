// Offline simulator speed: simulated seconds per wall-clock second (must be > 1, far above).
#include <benchmark/benchmark.h>

#include <chrono>

#include "sim/maze.hpp"
#include "sim/scenarios.hpp"

using namespace botlab;
using namespace botlab::sim;

static void BM_OfflineScenario(benchmark::State& state, const char* name) {
  Scenario s = make_scenario(name, BOTLAB_DATA_DIR);
  s.run.duration_s = 10.0;
  double sim_seconds = 0.0, wall = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    size_t bytes = 0;
    const OfflineResult r =
        run_scenario(s, [&bytes](int64_t, const std::string&, const std::vector<uint8_t>& b) { bytes += b.size(); });
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sim_seconds += r.sim_seconds;
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["realtime_factor"] = sim_seconds / wall;
}
BENCHMARK_CAPTURE(BM_OfflineScenario, drive_square, "drive_square")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OfflineScenario, drive_maze_full_rays, "drive_maze_full_rays")->Unit(benchmark::kMillisecond);

static void BM_LidarRevolutionInMaze(benchmark::State& state) {
  const Maze maze = Maze::generate(MazeParams{});
  LidarParams p;
  p.full_rays = state.range(0) != 0;
  int64_t t = 0;
  LidarSim lidar(p, Pose2D{}, 0);
  const PoseAt still = [](int64_t) { return Pose2D{0.0, 0.0, 0.3}; };
  for (auto _ : state) {
    t += 142857;
    benchmark::DoNotOptimize(lidar.advance(t, still, maze.world()));
  }
}
BENCHMARK(BM_LidarRevolutionInMaze)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
