// SLAM benchmarks: one particle-filter update (resample, action model, sensor model over every
// ray of a full scan, estimate) for 100 ... 10000 particles, as time per update, updates per
// second and nanoseconds per particle-ray (the report's Table V: 7, 6, 3 Hz for 100, 500, 1000
// particles on a Raspberry Pi); the distance-field update after mapping a scan; and a full SLAM
// replay of logs/drive_maze.log as a multiple of real time (with the pose graph too, and its costs);
// the optimisation of pose graphs of 300 - 3000 nodes.
#include <benchmark/benchmark.h>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/channels.hpp"
#include "common/conversions.hpp"
#include "common/lcm_log.hpp"
#include "common/time.hpp"
#include "slam/pose_graph.hpp"
#include "slam/slam_system.hpp"
#include "synthetic_world.hpp"

namespace botlab::slam {
namespace {

struct Fixture {
  OccupancyGrid world = testing::make_world(0.025);
  LaserScan scan;
  SlamParams params;
  Fixture() {
    testing::SyntheticOptions o;
    o.duration = 3.0;
    o.rays = 1143;  // a full RPLidar revolution at 8000 samples/s and 7 Hz
    scan = testing::make_log(world, o).scans.back();
    params.mapping.width_m = params.mapping.height_m = 8.0;
    params.mapping.origin_x = params.mapping.origin_y = -4.0;
  }
};

void BM_ParticleFilterUpdate(benchmark::State& state) {
  static Fixture fx;
  const int n = static_cast<int>(state.range(0));
  ParticleFilterParams fp;
  fp.resample_threshold = 1.0;  // resample at every update, as the report does
  ParticleFilter filter(fp);
  SensorModel sensor(fx.params.sensor, fx.params.mapping);
  sensor.set_map(fx.world);
  ActionModel action(fx.params.action);
  action.update_odometry({0, 0, 0});
  action.update_odometry({0.05, 0.0, 0.02});
  filter.initialize_at({-1.5, -1.0, 0.0}, n);
  sensor.prepare_scan(fx.scan, {fx.scan.start_time(), {}}, {fx.scan.end_time(), {0.05, 0, 0.02}});
  for (auto _ : state) {
    filter.resample();
    filter.predict(action);
    filter.weight(sensor);
    benchmark::DoNotOptimize(filter.estimate());
  }
  const double rays = sensor.num_rays();
  state.counters["rays"] = rays;
  state.counters["updates_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  // Seconds per (particle x ray), shown by the benchmark library as ns when printed with kInvert.
  state.counters["s_per_particle_ray"] = benchmark::Counter(static_cast<double>(state.iterations()) * n * rays,
                                                            benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ParticleFilterUpdate)->Arg(100)->Arg(500)->Arg(1000)->Arg(5000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_MapUpdateWithDistanceField(benchmark::State& state) {
  static Fixture fx;
  SlamParams p;  // the MBot default grid: 20 m x 20 m at 0.025 m
  Mapper mapper(p.mapping);
  SensorModel sensor(p.sensor, p.mapping);
  OccupancyGrid grid = Mapper::make_grid(p.mapping);
  sensor.set_map(grid);
  const StampedPose a{fx.scan.start_time(), {-1.5, -1.0, 0}}, b{fx.scan.end_time(), {-1.45, -1.0, 0}};
  for (auto _ : state) {
    mapper.update(grid, fx.scan, a, b);
    sensor.update_map(grid, mapper.changed());
  }
}
BENCHMARK(BM_MapUpdateWithDistanceField)->Unit(benchmark::kMillisecond);

void BM_ReplayDriveMaze(benchmark::State& state) {
  const std::string path = std::string(BOTLAB_REPO_DIR) + "/logs/drive_maze.log";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("logs/drive_maze.log missing");
    return;
  }
  const auto events = read_log(path);
  const double log_seconds = (events.back().timestamp - events.front().timestamp) * 1e-6;
  SlamParams p;
  p.filter.num_particles = static_cast<int>(state.range(0));
  p.scan_match.odometry = state.range(1) != 0;  // the scan-matched proposal (default on)
  p.pose_graph.enabled = state.range(2) != 0;
  double wall = 0.0;
  int64_t updates = 0;
  ScanGraphCounters graph;
  for (auto _ : state) {
    Stopwatch watch;
    SlamSystem slam(p, Mode::kFullSlam);
    for (const auto& ev : events) {
      if (ev.channel == channels::kOdometry) {
        if (auto m = ev.decode<mbot_lcm_msgs::pose2D_t>()) slam.add_odometry(stamped(*m));
      } else if (ev.channel == channels::kLidar) {
        if (auto m = ev.decode<mbot_lcm_msgs::lidar_t>()) slam.process_scan(scan_from_lcm(*m));
      }
    }
    benchmark::DoNotOptimize(slam.pose());
    wall += watch.elapsed_seconds();
    updates += slam.counters().updates;
    graph = slam.scan_graph().counters();
  }
  state.counters["x_real_time"] = log_seconds * static_cast<double>(state.iterations()) / wall;
  state.counters["ms_per_scan"] = 1e3 * wall / static_cast<double>(std::max<int64_t>(1, updates));
  if (p.pose_graph.enabled) {  // the last run's pose graph: cost per node, per search, per optimisation
    const auto per = [](double s, int64_t n) { return 1e3 * s / static_cast<double>(std::max<int64_t>(1, n)); };
    state.counters["chain_ms_per_node"] = per(graph.chain_seconds, graph.nodes);
    state.counters["loop_ms_per_search"] = per(graph.loop_seconds, graph.loop_searches);
    state.counters["optimise_ms"] = per(graph.optimise_seconds, graph.optimisations);
    state.counters["closures"] = static_cast<double>(graph.loop_closures);
    state.counters["redraws"] = static_cast<double>(graph.rerenders);
  }
}
// Args: particles, scan matching (1 = the default proposal, 0 = odometry only), pose graph (0 =
// off, the default; 1 = on): the difference of ms_per_scan is the matcher's, or the graph's, cost
// per scan.
BENCHMARK(BM_ReplayDriveMaze)
    ->ArgNames({"particles", "match", "graph"})
    ->Args({500, 1, 0})
    ->Args({1000, 1, 0})
    ->Args({1000, 0, 0})
    ->Args({1000, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// Optimisation of a pose graph of N nodes on a ring of 1 m steps whose chain edges carry a heading
// bias, closed by a loop edge every 50 nodes to the node one lap earlier (three laps).
void BM_PoseGraphOptimise(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int lap = std::max(100, n / 3);
  const double turn = 2.0 * M_PI / lap;
  PoseGraph base;
  Pose2D truth{}, est{};
  std::vector<Pose2D> truths{truth};
  base.add_node(est);
  for (int k = 1; k < n; ++k) {
    const Pose2D m{1.0, 0.0, turn};
    truth = compose(truth, m);
    est = compose(est, {m.x, m.y, m.theta + 0.002});
    truths.push_back(truth);
    base.add_node(est);
    base.add_edge({k - 1, k, m, 0.02, 0.01, false});
    if (k >= lap && k % 50 == 0) base.add_edge({k - lap, k, relative(truths[static_cast<size_t>(k - lap)], truth), 0.03, 0.01, true});
  }
  PoseGraphSummary s;
  for (auto _ : state) {
    PoseGraph g = base;
    s = g.optimize({});
    benchmark::DoNotOptimize(g.nodes().back());
  }
  state.counters["iterations"] = s.iterations;
  state.counters["loop_edges"] = static_cast<double>(base.loop_edges());
}
BENCHMARK(BM_PoseGraphOptimise)->ArgName("nodes")->Arg(300)->Arg(1000)->Arg(3000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace botlab::slam
BENCHMARK_MAIN();
