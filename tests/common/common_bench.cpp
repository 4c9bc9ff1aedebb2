// Benchmarks of the foundation: .map parsing, safe LCM decoding of a full lidar scan, pose math.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "common/lcm_codec.hpp"
#include "common/map_file.hpp"
#include "common/pose2d.hpp"

using namespace botlab;

static void BM_ParseMapFile(benchmark::State& state) {
  std::ifstream in(std::string(BOTLAB_DATA_DIR) + "/botlab_astar/wide.map");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  for (auto _ : state) {
    auto grid = parse_map_text(text);
    benchmark::DoNotOptimize(grid.cells().data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_ParseMapFile)->Unit(benchmark::kMillisecond);

static void BM_DecodeLidarScan(benchmark::State& state) {
  mbot_lcm_msgs::lidar_t scan;
  scan.utime = 1;
  scan.num_ranges = static_cast<int32_t>(state.range(0));
  for (int i = 0; i < scan.num_ranges; ++i) {
    scan.ranges.push_back(1.0f);
    scan.thetas.push_back(0.01f * static_cast<float>(i));
    scan.times.push_back(i);
    scan.intensities.push_back(0.0f);
  }
  const auto bytes = encode_message(scan);
  for (auto _ : state) {
    auto msg = decode_message<mbot_lcm_msgs::lidar_t>(bytes.data(), static_cast<int64_t>(bytes.size()));
    benchmark::DoNotOptimize(msg);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * scan.num_ranges);
}
BENCHMARK(BM_DecodeLidarScan)->Arg(290)->Arg(1150);

static void BM_PoseCompose(benchmark::State& state) {
  Pose2D p{0.1, 0.2, 0.3};
  const Pose2D step{0.01, 0.0, 0.001};
  for (auto _ : state) {
    p = compose(p, step);
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_PoseCompose);

BENCHMARK_MAIN();
