// SLAM on synthetic data: scans cast with botlab::cast_ray in a known world along a known
// trajectory, with biased and noisy odometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "slam/evaluation.hpp"
#include "slam/slam_system.hpp"
#include "synthetic_world.hpp"

namespace botlab::slam {
namespace {

using testing::blank;
using testing::feed;
using testing::make_log;
using testing::make_world;
using testing::SyntheticLog;
using testing::SyntheticOptions;
using testing::truth_at;

constexpr double kCell = 0.025;

SlamParams world_params() {
  SlamParams p = testing::world_slam_params(kCell, 300);
  // The synthetic odometry errs far more than the simulator's (3 % scale, 0.03 rad/m): a broader
  // proposal and the report's untempered likelihood with resampling at every update.
  p.action.min_sigma_trans = 0.005;
  p.action.min_sigma_rot = 0.01;
  p.sensor.likelihood_scale = 1.0;
  p.filter.resample_threshold = 1.0;
  return p;
}

struct Errors {
  double rms_xy = 0, max_xy = 0, rms_theta = 0;
  int n = 0;
};

Errors run(SlamSystem& slam, const SyntheticLog& log, bool feed_truth = false) {
  size_t oi = 0, ti = 0;
  Errors e;
  double s2 = 0, t2 = 0;
  for (const LaserScan& scan : log.scans) {
    while (oi < log.odometry.size() && log.odometry[oi].utime <= scan.end_time() + 20000) slam.add_odometry(log.odometry[oi++]);
    while (feed_truth && ti < log.truth.size() && log.truth[ti].utime <= scan.end_time() + 20000) slam.add_external_pose(log.truth[ti++]);
    if (!slam.process_scan(scan)) continue;
    const Pose2D truth = truth_at(log, slam.pose().utime);
    const double d = distance(truth, slam.pose().pose);
    const double a = angle_diff(truth.theta, slam.pose().pose.theta);
    s2 += d * d;
    t2 += a * a;
    e.max_xy = std::max(e.max_xy, d);
    ++e.n;
  }
  e.rms_xy = std::sqrt(s2 / std::max(1, e.n));
  e.rms_theta = std::sqrt(t2 / std::max(1, e.n));
  return e;
}

TEST(SlamSystem, MappingOnlyWithTruePosesReproducesTheWalls) {
  const OccupancyGrid world = make_world(kCell);
  SyntheticOptions o;
  o.duration = 22.0;
  const SyntheticLog log = make_log(world, o);
  SlamSystem slam(world_params(), Mode::kMappingOnly);
  run(slam, log, true);
  const MapQuality q = map_quality(slam.map(), world);
  EXPECT_GE(q.precision, 0.9);
  EXPECT_GE(q.recall, 0.9);
  EXPECT_GE(q.free_agreement, 0.95);
  EXPECT_GT(q.true_observable, 500);
  EXPECT_EQ(slam.counters().skipped_no_pose, 0);
}

TEST(SlamSystem, LocalizationOnTheKnownMapTracks) {
  const OccupancyGrid world = make_world(kCell);
  SyntheticOptions o;
  const SyntheticLog log = make_log(world, o);
  SlamSystem slam(world_params(), Mode::kLocalizationOnly);
  slam.set_map(world);
  slam.set_initial_pose(log.truth.front().pose);
  const Errors e = run(slam, log);
  EXPECT_GT(e.n, 100);
  EXPECT_LT(e.rms_xy, 0.02);
  EXPECT_LT(e.rms_theta, 1.0 * M_PI / 180);
}

/// Relocalizes `slam` globally on `map` over `log`: it converges within 5 cm and 3 deg of the truth.
void expect_relocalizes(SlamSystem& slam, const OccupancyGrid& map, const SyntheticLog& log) {
  slam.set_map(map);
  slam.request_relocalization();
  run(slam, log);
  ASSERT_TRUE(slam.relocalization().converged);
  const Pose2D truth = truth_at(log, slam.relocalization().utime);
  EXPECT_LT(distance(truth, slam.relocalization().pose), 0.05);
  EXPECT_LT(std::abs(angle_diff(truth.theta, slam.relocalization().pose.theta)), 3 * M_PI / 180);
}

TEST(SlamSystem, OdometryAloneDrifts) {  // the data is hard enough that the filter must work
  const OccupancyGrid world = make_world(kCell);
  const SyntheticLog log = make_log(world, SyntheticOptions{});
  SlamSystem slam(world_params(), Mode::kActionOnly);
  slam.set_initial_pose(log.truth.front().pose);
  const Errors e = run(slam, log);
  EXPECT_GT(e.max_xy, 0.1);
}

TEST(SlamSystem, FullSlamStaysWithinAFewCentimetres) {
  const OccupancyGrid world = make_world(kCell);
  SyntheticOptions o;
  o.duration = 25.0;
  const SyntheticLog log = make_log(world, o);
  SlamSystem slam(world_params(), Mode::kFullSlam);
  slam.set_initial_pose(log.truth.front().pose);
  const Errors e = run(slam, log);
  EXPECT_LT(e.rms_xy, 0.04);
  EXPECT_LT(e.max_xy, 0.10);
  EXPECT_LT(e.rms_theta, 1.5 * M_PI / 180);
}

TEST(SlamSystem, RelocalizationFindsThePose) {
  const OccupancyGrid world = make_world(kCell);
  SyntheticOptions o;
  o.duration = 10.0;
  const SyntheticLog log = make_log(world, o);
  SlamSystem slam(world_params(), Mode::kLocalizationOnly);
  ASSERT_NO_FATAL_FAILURE(expect_relocalizes(slam, world, log));
  const Pose2D end_truth = truth_at(log, slam.pose().utime);
  EXPECT_LT(distance(end_truth, slam.pose().pose), 0.05);
}

// The maze explorer's second part: SLAM switched (MBOT_SYSTEM_RESET) from full SLAM to
// localization relocalizes on the map it has built, and leaves that map as it is.
TEST(SlamSystem, ResetToLocalizationRelocalizesOnTheMapBuiltSoFar) {
  // Full SLAM for 18 s, then a reset to localization without the pose and a global relocalization
  // on the map built so far, for filter seeds 1-12. The room is almost symmetric under a half
  // turn, so a seed may settle on the twin; the filter declares convergence at a 5 cm spread, so
  // the pose at that moment may be a few centimetres off before tracking sharpens it.
  // Measured (seeds 1-12): 11 end within 2 cm; at convergence 0.8-8.5 cm; seed 10 on the twin.
  const OccupancyGrid world = make_world(kCell);
  SyntheticOptions o;
  o.duration = 30.0;
  const SyntheticLog log = make_log(world, o);
  int tracked = 0, close_at_convergence = 0;
  for (int seed = 1; seed <= 12; ++seed) {
    SlamParams p = world_params();
    p.filter.seed = seed;
    SlamSystem slam(p, Mode::kFullSlam);
    slam.set_initial_pose(log.truth.front().pose);
    const int64_t t0 = log.scans.front().end_time();
    const int64_t half = t0 + 18'000'000;
    size_t oi = 0;
    feed(slam, log, t0, half, oi);
    const OccupancyGrid built = slam.map();
    EXPECT_GE(map_quality(built, world).precision, 0.9);
    slam.reset(Mode::kLocalizationOnly, false);
    slam.request_relocalization();
    feed(slam, log, half, INT64_MAX, oi);
    ASSERT_TRUE(slam.relocalization().converged) << "seed " << seed;
    const Pose2D truth = truth_at(log, slam.relocalization().utime);
    const double at = distance(truth, slam.relocalization().pose);
    const Pose2D end_truth = truth_at(log, slam.pose().utime);
    const double end = distance(end_truth, slam.pose().pose);
    const double end_deg = std::abs(angle_diff(end_truth.theta, slam.pose().pose.theta)) * 180 / M_PI;
    std::printf("seed %d: at convergence %.3f m, at the end %.3f m %.2f deg\n", seed, at, end, end_deg);
    close_at_convergence += at < 0.1;
    tracked += end < 0.05 && end_deg < 3.0;
    EXPECT_EQ(slam.map().cells(), built.cells());  // localization does not map
  }
  EXPECT_GE(tracked, 11);
  EXPECT_GE(close_at_convergence, 11);
}

TEST(SlamSystem, ResetToLocalizationRetainingThePoseKeepsMapAndPose) {
  const OccupancyGrid world = make_world(kCell);
  SyntheticOptions o;
  o.duration = 25.0;
  const SyntheticLog log = make_log(world, o);
  SlamSystem slam(world_params(), Mode::kFullSlam);
  slam.set_initial_pose(log.truth.front().pose);
  const int64_t t0 = log.scans.front().end_time();
  const int64_t half = t0 + 15'000'000;
  size_t oi = 0;
  feed(slam, log, t0, half, oi);
  const OccupancyGrid built = slam.map();
  slam.reset(Mode::kLocalizationOnly, true);
  feed(slam, log, half, INT64_MAX, oi);
  EXPECT_FALSE(slam.relocalizing());
  const Pose2D end_truth = truth_at(log, slam.pose().utime);
  EXPECT_LT(distance(end_truth, slam.pose().pose), 0.05);
  EXPECT_EQ(slam.map().cells(), built.cells());
}

// Full SLAM anew (no pose retained) starts a new map.
TEST(SlamSystem, ResetToFullSlamWithoutThePoseStartsANewMap) {
  const OccupancyGrid world = make_world(kCell);
  SyntheticOptions o;
  o.duration = 8.0;
  const SyntheticLog log = make_log(world, o);
  SlamSystem slam(world_params(), Mode::kFullSlam);
  size_t oi = 0;
  feed(slam, log, INT64_MIN, INT64_MAX, oi);
  ASSERT_FALSE(blank(slam.map()));
  slam.reset(Mode::kFullSlam, false);
  EXPECT_TRUE(blank(slam.map()));
}

TEST(SlamSystem, ReplayIsDeterministic) {
  const OccupancyGrid world = make_world(kCell);
  SyntheticOptions o;
  o.duration = 6.0;
  const SyntheticLog log = make_log(world, o);
  SlamSystem a(world_params(), Mode::kFullSlam), b(world_params(), Mode::kFullSlam);
  run(a, log);
  run(b, log);
  EXPECT_EQ(a.pose().pose.x, b.pose().pose.x);
  EXPECT_EQ(a.pose().pose.theta, b.pose().pose.theta);
  EXPECT_EQ(a.map().cells(), b.map().cells());
}

TEST(SlamSystem, BadInputIsCountedNotFatal) {
  const OccupancyGrid world = make_world(kCell);
  SyntheticOptions o;
  o.duration = 3.0;
  const SyntheticLog log = make_log(world, o);
  SlamSystem slam(world_params(), Mode::kFullSlam);
  // No odometry yet: scans are skipped.
  EXPECT_FALSE(slam.process_scan(log.scans[0]));
  EXPECT_EQ(slam.counters().skipped_no_pose, 1);
  for (const auto& od : log.odometry) slam.add_odometry(od);
  EXPECT_FALSE(slam.add_odometry(log.odometry[3]));  // duplicate / out of order
  EXPECT_FALSE(slam.add_odometry({log.odometry.back().utime + 1, {NAN, 0, 0}}));
  EXPECT_EQ(slam.counters().odometry_rejected, 2);
  EXPECT_TRUE(slam.process_scan(log.scans[1]));
  EXPECT_FALSE(slam.process_scan(log.scans[1]));  // same timestamp again
  EXPECT_FALSE(slam.process_scan(log.scans[0]));  // older
  EXPECT_EQ(slam.counters().skipped_out_of_order, 2);
  LaserScan garbage = log.scans[2];
  for (size_t i = 0; i < garbage.ranges.size(); ++i) {
    garbage.ranges[i] = i % 3 == 0 ? NAN : (i % 3 == 1 ? -5.0f : std::numeric_limits<float>::infinity());
  }
  EXPECT_TRUE(slam.process_scan(garbage));
  EXPECT_GT(slam.counters().invalid_rays, 0);
  LaserScan mismatched = log.scans[3];
  mismatched.thetas.pop_back();
  EXPECT_FALSE(slam.process_scan(mismatched));
  EXPECT_EQ(slam.counters().skipped_empty, 1);
  EXPECT_TRUE(slam.process_scan(log.scans[4]));
  EXPECT_TRUE(std::isfinite(slam.pose().pose.x));
  for (int8_t v : slam.map().cells()) ASSERT_GE(v, -128);
}

TEST(SlamSystem, AMatchThatClearlyBeatsTheOdometryCorrectsItAtOnce) {
  // Odometry reading 70 % long is 3 cm off per scan, more than a match may move the prediction
  // in a flat score landscape (max_correction_xy): near walls the prediction scores far worse
  // than the match, so the correction is taken whole and the pose stays with the scans.
  const OccupancyGrid world = make_world(kCell);
  SyntheticOptions o;
  o.duration = 20.0;
  o.odom_scale_error = 0.7;
  const SyntheticLog log = make_log(world, o);
  SlamParams p = world_params();
  ASSERT_GT(p.scan_match.max_correction_xy, 0.0);
  ASSERT_LT(o.speed * o.odom_scale_error / o.scan_rate, 1.5 * p.scan_match.max_correction_xy + 0.01);
  ASSERT_GT(o.speed * o.odom_scale_error / o.scan_rate, p.scan_match.max_correction_xy);
  SlamSystem slam(p, Mode::kFullSlam);
  slam.set_initial_pose(log.truth.front().pose);
  const Errors e = run(slam, log);
  std::printf("odometry 70 %% long: RMS %.4f m, max %.4f m\n", e.rms_xy, e.max_xy);
  // Measured 0.047 m RMS; 0.042 m with no limit on the correction, 0.40 m with the limit always on.
  EXPECT_LT(e.rms_xy, 0.06);
  EXPECT_LT(e.max_xy, 0.15);
}

TEST(SlamParams, AbsurdValuesAreClearErrors) {
  SlamParams p;
  p.filter.num_particles = 0;
  EXPECT_THROW(SlamSystem(p, Mode::kFullSlam), std::invalid_argument);
  p = SlamParams{};
  p.mapping.meters_per_cell = -1;
  EXPECT_THROW(SlamSystem(p, Mode::kFullSlam), std::invalid_argument);
  p = SlamParams{};
  p.mapping.width_m = 1e6;
  EXPECT_THROW(SlamSystem(p, Mode::kFullSlam), std::invalid_argument);
  p = SlamParams{};
  p.sensor.sigma_hit = 0;
  EXPECT_THROW(SlamSystem(p, Mode::kFullSlam), std::invalid_argument);
  p = SlamParams{};
  p.sensor.ray_stride = 0;
  EXPECT_THROW(SlamSystem(p, Mode::kFullSlam), std::invalid_argument);
  p = SlamParams{};
  p.scan_match.free_correction_gain = 2;
  EXPECT_THROW(SlamSystem(p, Mode::kFullSlam), std::invalid_argument);
  p = SlamParams{};
  p.scan_match.max_correction_xy = -0.1;
  EXPECT_THROW(SlamSystem(p, Mode::kFullSlam), std::invalid_argument);
  p = SlamParams{};
  p.mapping.hit_odds = 500;
  try {
    SlamSystem s(p, Mode::kFullSlam);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hit_odds"), std::string::npos);
  }
}


int obstacle_cells(const OccupancyGrid& map, int threshold) {
  return static_cast<int>(std::count_if(map.cells().begin(), map.cells().end(), [&](int8_t v) { return v > threshold; }));
}

TEST(SlamSystem, FullSlamAnchorsTheNewMapOnItsFirstScan) {
  // The start pose is known: its scan's walls are obstacles for the sensor model at once, so the
  // filter and the scan matcher have a map from the first update on (instead of following
  // odometry for ~7 scans, whose heading error would rotate the whole map).
  const OccupancyGrid world = make_world(kCell);
  SyntheticOptions o;
  o.duration = 1.0;
  o.still_time = 0.0;
  const SyntheticLog log = make_log(world, o);
  for (const bool anchor : {true, false}) {
    SlamParams p = world_params();
    p.mapping.anchor_first_scan = anchor;
    SlamSystem slam(p, Mode::kFullSlam);
    size_t oi = 0;
    feed(slam, log, INT64_MIN, log.scans.front().end_time() + 1, oi);
    ASSERT_EQ(slam.counters().updates, 1);
    const int obstacles = obstacle_cells(slam.map(), p.sensor.occupied_threshold);
    if (anchor) {
      EXPECT_GT(obstacles, 200) << "the first scan's hits are obstacles";
    } else {
      EXPECT_EQ(obstacles, 0) << "one hit is not an obstacle";
    }
  }
}

TEST(SlamSystem, FullSlamGrowsTheMapFromASmallStartAndTracksAsOnTheWholeGrid) {
  // The map starts as 2 m x 2 m around the robot; the room is 8 m x 8 m. With mapping.grow the map
  // grows to hold every ray (the likelihood field and the scan matcher follow), nothing is
  // clipped, and the filter tracks as well as on a grid that held the room from the start.
  const OccupancyGrid world = make_world(kCell);
  SyntheticOptions o;
  o.duration = 25.0;
  const SyntheticLog log = make_log(world, o);
  const Pose2D start = log.truth.front().pose;
  SlamParams whole = world_params(), small = world_params();
  small.mapping.width_m = small.mapping.height_m = 2.0;
  small.mapping.origin_x = start.x - 1.0;
  small.mapping.origin_y = start.y - 1.0;
  small.mapping.grow_step_m = 0.5;
  SlamSystem a(whole, Mode::kFullSlam), b(small, Mode::kFullSlam);
  a.set_initial_pose(start);
  b.set_initial_pose(start);
  const Errors ea = run(a, log), eb = run(b, log);
  EXPECT_GT(b.counters().map_growths, 0);
  EXPECT_EQ(b.counters().clipped_scans, 0);
  const OccupancyGrid& m = b.map();  // holds the room's inner faces, +-3.8 m
  EXPECT_LE(m.origin_x(), -3.8);
  EXPECT_LE(m.origin_y(), -3.8);
  EXPECT_GE(m.origin_x() + m.width() * kCell, 3.8);
  EXPECT_GE(m.origin_y() + m.height() * kCell, 3.8);
  EXPECT_LT(eb.rms_xy, 0.02);
  EXPECT_LT(eb.rms_xy, 1.5 * ea.rms_xy + 0.002);
  EXPECT_GE(map_quality(b.map(), world).recall, 0.9);
  // Without growth the same start clips the room: the test above would fail.
  small.mapping.grow = false;
  SlamSystem c(small, Mode::kFullSlam);
  c.set_initial_pose(start);
  run(c, log);
  EXPECT_GT(c.counters().clipped_scans, 100);
  EXPECT_EQ(c.map().width() * kCell, 2.0);
  EXPECT_LT(map_quality(c.map(), world).recall, 0.5);
}

TEST(SlamSystem, TheScanMatcherCountsNewWallsAsObstaclesBeforeTheSensorModelDoes) {
  // A map whose walls are young (log-odds 12: four net hits): obstacles for the matcher
  // (scan_match.occupied_threshold 9), not yet for the sensor model (20). Full SLAM on it matches
  // its next scans; with the matcher's threshold at the sensor model's it finds nothing to match
  // until its own hits have raised the walls above 20 (three scans).
  OccupancyGrid young = make_world(kCell);
  for (int8_t& v : young.cells()) v = v > 0 ? 12 : v;
  SyntheticOptions o;
  o.duration = 1.0;
  o.still_time = 0.0;  // driving: every scan is matched
  const SyntheticLog log = make_log(young, o);
  ASSERT_GE(log.scans.size(), 3u);
  for (const int threshold : {9, 20}) {
    SlamParams p = world_params();
    p.scan_match.occupied_threshold = threshold;
    SlamSystem slam(p, Mode::kFullSlam);
    slam.set_map(young);
    slam.set_initial_pose(log.truth.front().pose);
    size_t oi = 0;
    ASSERT_EQ(feed(slam, log, INT64_MIN, log.scans[2].end_time() + 1, oi), 3);
    const SlamCounters& c = slam.counters();
    EXPECT_EQ(c.scan_matched + c.scan_match_rejected + c.scan_match_degenerate, 2) << "scans 2 and 3 are matched";
    EXPECT_EQ(c.scan_matched, threshold == 9 ? 2 : 0) << threshold;
  }
}

TEST(SlamSystem, ScanMatchedProposalBeatsOdometryOnTheFilterAlone) {
  // The synthetic odometry errs 3 % in scale and 0.03 rad/m in heading: drawing the particles
  // around the scan match tracks the truth closer than moving them by odometry.
  const OccupancyGrid world = make_world(kCell);
  SyntheticOptions o;
  o.duration = 25.0;
  const SyntheticLog log = make_log(world, o);
  SlamParams with = world_params(), without = world_params();
  with.scan_match.odometry = true;
  without.scan_match.odometry = false;
  SlamSystem a(with, Mode::kFullSlam), b(without, Mode::kFullSlam);
  a.set_initial_pose(log.truth.front().pose);
  b.set_initial_pose(log.truth.front().pose);
  const Errors ea = run(a, log), eb = run(b, log);
  EXPECT_GT(a.counters().scan_matched, a.counters().filter_updates / 2);
  EXPECT_EQ(b.counters().scan_matched, 0);
  EXPECT_LT(ea.rms_xy, 0.02);
  EXPECT_LT(ea.rms_xy, eb.rms_xy);
}


TEST(SlamSystem, RelocalizationConvergesWhileTheRobotStandsStill) {
  // The maze explorer's robot stands where it was put until SLAM has relocalized: no motion,
  // only scans. The spread the roughening leaves must still count as converged.
  const OccupancyGrid world = make_world(kCell);
  SyntheticOptions o;
  o.duration = 4.0;
  o.still_time = 4.0;
  const SyntheticLog log = make_log(world, o);
  SlamSystem slam(world_params(), Mode::kLocalizationOnly);
  expect_relocalizes(slam, world, log);
}


TEST(SlamSystem, FullSlamWithThePoseGraphTracksAndItsMapIsDrawnFromTheGraph) {
  // pose_graph.enabled: every filter update is a node; the stadium loop driven past its start
  // closes loops (loop_min_path below one lap), the graph is optimised, and the map is drawn anew
  // from the nodes' scans. Tracking stays as good as without the graph, the map as complete.
  const OccupancyGrid world = testing::make_world(kCell);
  testing::SyntheticOptions o;
  o.duration = 50.0;  // 1.2 laps of 12.3 m
  const testing::SyntheticLog log = testing::make_log(world, o);
  SlamParams with = world_params(), without = world_params();
  with.filter.num_particles = without.filter.num_particles = 100;
  with.pose_graph.enabled = true;
  with.pose_graph.loop_min_path = 8.0;
  SlamSystem a(without, Mode::kFullSlam), b(with, Mode::kFullSlam);
  a.set_initial_pose(log.truth.front().pose);
  b.set_initial_pose(log.truth.front().pose);
  const Errors ea = run(a, log), eb = run(b, log);
  const ScanGraphCounters& g = b.scan_graph().counters();
  EXPECT_EQ(g.nodes, b.counters().filter_updates + 1);  // the first scan is node 0
  EXPECT_GT(g.loop_closures, 0);
  EXPECT_GT(g.rerenders, 0);
  EXPECT_EQ(a.scan_graph().size(), 0u);
  std::cout << "without graph rms " << ea.rms_xy << " m, with " << eb.rms_xy << " m; " << g.loop_closures
            << " closures, " << g.rerenders << " redraws; seconds: chain " << g.chain_seconds << ", loops "
            << g.loop_seconds << ", optimisation " << g.optimise_seconds << "\n";
  EXPECT_LT(eb.rms_xy, 0.03);
  EXPECT_LT(eb.rms_xy, 1.5 * ea.rms_xy + 0.005);
  EXPECT_GE(map_quality(b.map(), world).recall, 0.9);
  EXPECT_GE(map_quality(b.map(), world).precision, 0.9 * map_quality(a.map(), world).precision);
  // A new map (reset without the pose) starts a new graph.
  b.reset(Mode::kFullSlam, false);
  EXPECT_EQ(b.scan_graph().size(), 0u);
}


TEST(SlamSystem, WithoutAGivenStartSlamStartsAtTheOdometryPoseAndPlacesTheNewMapAroundIt) {
  // The map frame is the odometry frame: odometry that reads (500, -300, 0.7) at the start (a
  // robot that drove before SLAM started, or odometry with its own origin) gives a first SLAM pose
  // equal to it, a map around it (no growth towards the origin, nothing clipped) and poses that
  // follow the truth in that frame.
  const OccupancyGrid world = testing::make_world(kCell);
  testing::SyntheticOptions o;
  o.duration = 12.0;
  testing::SyntheticLog log = testing::make_log(world, o);
  const Pose2D frame{500.0, -300.0, 0.7};
  const Pose2D odom0 = log.odometry.front().pose, truth0 = log.truth.front().pose;
  for (auto& p : log.odometry) p.pose = compose(frame, relative(odom0, p.pose));
  // A map left around the origin would have to grow 500 m (beyond mapping.max_size_m): clipped.
  SlamSystem slam(world_params(), Mode::kFullSlam);
  size_t oi = 0;
  ASSERT_GT(testing::feed(slam, log, 0, log.scans.front().end_time() + 1, oi), 0);
  const Pose2D first = slam.pose().pose;
  EXPECT_NEAR(first.x, 500.0, 0.02);  // odometry is still at the start while the robot stands
  EXPECT_NEAR(first.y, -300.0, 0.02);
  EXPECT_NEAR(first.theta, 0.7, 0.01);
  const OccupancyGrid& m = slam.map();
  EXPECT_LT(m.origin_x(), 500.0);
  EXPECT_GT(m.origin_x() + m.width() * m.meters_per_cell(), 500.0);
  EXPECT_LT(m.origin_y(), -300.0);
  EXPECT_GT(m.origin_y() + m.height() * m.meters_per_cell(), -300.0);
  testing::feed(slam, log, log.scans.front().end_time() + 1, INT64_MAX, oi);
  EXPECT_EQ(slam.counters().clipped_scans, 0);
  EXPECT_LT(slam.map().width() * slam.map().meters_per_cell(), 40.0);
  // The truth in the odometry's frame.
  const Pose2D end_truth = compose(frame, relative(truth0, testing::truth_at(log, slam.pose().utime)));
  EXPECT_LT(distance(end_truth, slam.pose().pose), 0.05);
  // A given start wins: the same log from set_initial_pose starts there.
  SlamSystem given(world_params(), Mode::kFullSlam);
  given.set_initial_pose(truth0);
  size_t og = 0;
  testing::feed(given, log, 0, log.scans.front().end_time() + 1, og);
  EXPECT_NEAR(given.pose().pose.x, truth0.x, 1e-9);
  EXPECT_NEAR(given.pose().pose.y, truth0.y, 1e-9);
}

}  // namespace
}  // namespace botlab::slam
