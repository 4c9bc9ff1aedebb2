#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <numbers>

#include "common/random.hpp"
#include "motion/safety_layer.hpp"
#include "motion/stuck_detector.hpp"

using namespace botlab;
using namespace botlab::motion;

namespace {

constexpr double kRadius = 0.1025;  // urdf/mbot_classic.urdf base cylinder
constexpr double kTopSpeed = 0.84;  // m/s, what the wheels allow

// Points every 1 cm along the segment a-b (robot frame).
void add_wall(std::vector<Point2>& pts, Point2 a, Point2 b) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const int n = std::max(1, static_cast<int>(len / 0.01));
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    pts.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
  }
}

std::vector<Point2> wall_ahead(double x) {
  std::vector<Point2> pts;
  add_wall(pts, {x, -1.0}, {x, 1.0});
  return pts;
}

// A straight corridor of `width` along x (the robot `offset` from its centre line).
std::vector<Point2> corridor(double width, double offset = 0.0) {
  std::vector<Point2> pts;
  add_wall(pts, {-3.0, 0.5 * width - offset}, {3.0, 0.5 * width - offset});
  add_wall(pts, {-3.0, -0.5 * width - offset}, {3.0, -0.5 * width - offset});
  return pts;
}

}  // namespace

TEST(SafetyLayer, StopAndSlowDownZonesAheadOfTheFootprint) {
  const SafetyParams p;
  const SafetyLayer layer(p, kRadius);
  const VelocityCommand cmd{0.4, 0.0};
  // Far away: clear, unchanged.
  auto pts = wall_ahead(2.0);
  SafetyResult r = layer.limit(cmd, &pts, 0.0);
  EXPECT_EQ(r.zone, SafetyZone::kClear);
  EXPECT_DOUBLE_EQ(r.command.v, 0.4);
  EXPECT_NEAR(r.gap, 2.0 - kRadius, 1e-9);
  // Inside the stop zone (gap <= stop_margin): forward speed 0, the turn rate kept.
  pts = wall_ahead(kRadius + p.stop_margin - 0.005);
  r = layer.limit(VelocityCommand{0.4, 0.7}, &pts, 0.0);
  EXPECT_EQ(r.zone, SafetyZone::kStop);
  EXPECT_EQ(r.command.v, 0.0);
  EXPECT_DOUBLE_EQ(r.command.omega, 0.7);
  // Slow-down zone: between the stop margin and the stopping distance at the commanded speed.
  const double slow_gap = p.stop_margin + 0.5 * layer.stopping_distance(0.4);
  pts = wall_ahead(kRadius + slow_gap);
  r = layer.limit(cmd, &pts, 0.0);
  EXPECT_EQ(r.zone, SafetyZone::kSlowdown);
  EXPECT_TRUE(r.limited);
  EXPECT_GT(r.command.v, 0.0);
  EXPECT_LT(r.command.v, 0.4);
  EXPECT_NEAR(r.command.v, layer.allowed_speed(slow_gap), 1e-9);
  // Just beyond the stopping distance: clear and unchanged.
  pts = wall_ahead(kRadius + p.stop_margin + layer.stopping_distance(0.4) + 0.01);
  r = layer.limit(cmd, &pts, 0.0);
  EXPECT_FALSE(r.limited);
  EXPECT_DOUBLE_EQ(r.command.v, 0.4);
  // The zone is in the direction of motion only: reversing away from the wall is not limited,
  // reversing towards one behind is.
  pts = wall_ahead(kRadius + 0.02);
  r = layer.limit(VelocityCommand{-0.3, 0.0}, &pts, 0.0);
  EXPECT_DOUBLE_EQ(r.command.v, -0.3);
  pts = wall_ahead(-(kRadius + 0.02));
  r = layer.limit(VelocityCommand{-0.3, 0.0}, &pts, 0.0);
  EXPECT_EQ(r.command.v, 0.0);
  r = layer.limit(VelocityCommand{0.3, 0.0}, &pts, 0.0);
  EXPECT_DOUBLE_EQ(r.command.v, 0.3);
  // A post beside the band does not limit; one in the band (off centre) does.
  std::vector<Point2> post = {{0.3, kRadius + p.side_margin + 0.01}};
  EXPECT_FALSE(layer.limit(cmd, &post, 0.0).limited);
  post = {{0.2, 0.08}};
  r = layer.limit(cmd, &post, 0.0);
  EXPECT_TRUE(r.limited);
  EXPECT_NEAR(r.gap, 0.2 - std::sqrt(kRadius * kRadius - 0.08 * 0.08), 1e-9);
}

TEST(SafetyLayer, StoppingDistanceAtTopSpeed) {
  const SafetyParams p;
  const SafetyLayer layer(p, kRadius);
  const double expected = kTopSpeed * p.reaction_time_s + kTopSpeed * kTopSpeed / (2.0 * p.max_deceleration);
  EXPECT_NEAR(layer.stopping_distance(kTopSpeed), expected, 1e-12);
  EXPECT_NEAR(layer.allowed_speed(p.stop_margin + expected), kTopSpeed, 1e-9);
  // At top speed the robot starts slowing as soon as the obstacle is within the stopping distance.
  auto pts = wall_ahead(kRadius + p.stop_margin + expected - 0.01);
  EXPECT_LT(layer.limit(VelocityCommand{kTopSpeed, 0.0}, &pts, 0.0).command.v, kTopSpeed);
  pts = wall_ahead(kRadius + p.stop_margin + expected + 0.01);
  EXPECT_DOUBLE_EQ(layer.limit(VelocityCommand{kTopSpeed, 0.0}, &pts, 0.0).command.v, kTopSpeed);

  // A robot that brakes at max_deceleration after reaction_time_s, fed 25 Hz commands from scans
  // that are up to a scan period old, stops before the wall from top speed and never touches it;
  // it stops outside the lidar's blind ring (0.15 m from its centre), so the wall stays in view.
  const double wall = 1.5;
  double x = 0.0, v = kTopSpeed, scan_x = 0.0;
  const double dt = 0.04, scan_period = 1.0 / 7.0;
  double since_scan = 0.0;
  std::deque<double> pending;  // commands in flight for reaction_time_s
  const int delay = static_cast<int>(std::floor(p.reaction_time_s / dt));
  for (int i = 0; i < delay; ++i) pending.push_back(kTopSpeed);
  for (int k = 0; k < 500; ++k) {
    if (since_scan >= scan_period) {
      scan_x = x;
      since_scan = 0.0;
    }
    const auto scan = wall_ahead(wall - scan_x);
    pending.push_back(layer.limit(VelocityCommand{kTopSpeed, 0.0}, &scan, since_scan).command.v);
    const double target = pending.front();
    pending.pop_front();
    v = target < v ? std::max(target, v - p.max_deceleration * dt) : target;
    x += v * dt;
    since_scan += dt;
    ASSERT_LT(x + kRadius, wall) << "touched the wall at step " << k;
  }
  EXPECT_LT(v, 0.02);
  EXPECT_GT(wall - x, 0.15);
}

TEST(SafetyLayer, NoFalseStopDrivingOrTurningInCorridors) {
  const SafetyLayer layer(SafetyParams{}, kRadius);
  // 0.4 m corridors and the simulator's mazes (0.61 m tiles, zero-thickness walls; 0.56 m beside a post).
  for (const double width : {0.4, 0.56, 0.61}) {
    for (const double offset : {0.0, 0.04, -0.05}) {
      const auto pts = corridor(width, offset);
      for (const double v : {0.1, 0.4, kTopSpeed}) {
        for (const double w : {0.0, 0.05, -0.05}) {  // straight, and the small corrections of a carrot
          const SafetyResult r = layer.limit(VelocityCommand{v, w}, &pts, 0.15);
          EXPECT_FALSE(r.limited) << "width " << width << " offset " << offset << " v " << v << " w " << w;
          EXPECT_DOUBLE_EQ(r.command.v, v);
        }
      }
      // Turning in place is always allowed.
      for (const double w : {3.0, -3.0}) {
        const SafetyResult r = layer.limit(VelocityCommand{0.0, w}, &pts, 0.15);
        EXPECT_DOUBLE_EQ(r.command.omega, w);
        EXPECT_FALSE(r.limited);
      }
    }
  }
  // An L-turn in a maze tile: walls ahead (x = 0.305) and on the right (y = -0.305), open to the
  // left. A left arc of radius 0.13 m stays clear of both.
  std::vector<Point2> corner;
  add_wall(corner, {0.305, -0.305}, {0.305, 0.9});
  add_wall(corner, {-0.9, -0.305}, {0.305, -0.305});
  const SafetyResult turn = layer.limit(VelocityCommand{0.2, 1.5}, &corner, 0.1);
  EXPECT_FALSE(turn.limited);
  // ... while driving straight on at 0.6 m/s into the wall ahead (0.2 m beyond the footprint) is
  // slowed (at 0.4 m/s it can still stop in time: not limited).
  EXPECT_TRUE(layer.limit(VelocityCommand{0.6, 0.0}, &corner, 0.1).limited);
  EXPECT_FALSE(layer.limit(VelocityCommand{0.4, 0.0}, &corner, 0.1).limited);
  // A right arc of 0.3 m radius at 0.6 m/s sweeps into the walls and is limited.
  EXPECT_TRUE(layer.limit(VelocityCommand{0.6, -2.0}, &corner, 0.1).limited);
}

TEST(SafetyLayer, StaleOrMissingScanIsReportedAndConfigurable) {
  SafetyParams p;
  const SafetyLayer allow(p, kRadius);
  const auto pts = wall_ahead(kRadius + 0.01);
  SafetyResult r = allow.limit(VelocityCommand{0.3, 0.1}, nullptr, 0.0);
  EXPECT_EQ(r.zone, SafetyZone::kStale);
  EXPECT_DOUBLE_EQ(r.command.v, 0.3);
  r = allow.limit(VelocityCommand{0.3, 0.1}, &pts, p.max_scan_age_s + 0.1);
  EXPECT_EQ(r.zone, SafetyZone::kStale);
  EXPECT_DOUBLE_EQ(r.command.v, 0.3);
  p.stale_scan_stops = true;
  const SafetyLayer stop(p, kRadius);
  r = stop.limit(VelocityCommand{0.3, 0.1}, nullptr, 0.0);
  EXPECT_EQ(r.command.v, 0.0);
  EXPECT_DOUBLE_EQ(r.command.omega, 0.1);
  // The age of a fresh scan counts: the robot drove |v|·age towards the obstacle since.
  const SafetyLayer layer(SafetyParams{}, kRadius);
  const auto near = wall_ahead(kRadius + 0.2);
  EXPECT_GT(layer.limit(VelocityCommand{0.4, 0.0}, &near, 0.0).command.v,
            layer.limit(VelocityCommand{0.4, 0.0}, &near, 0.2).command.v);
  // Disabled: nothing is limited.
  SafetyParams off;
  off.enabled = false;
  EXPECT_DOUBLE_EQ(SafetyLayer(off, kRadius).limit(VelocityCommand{0.4, 0.0}, &pts, 0.0).command.v, 0.4);
}

TEST(SafetyLayer, ScanPointsInTheRobotFrame) {
  mbot_lcm_msgs::lidar_t scan{};
  scan.num_ranges = 4;
  scan.ranges = {1.0f, 2.0f, 0.0f, std::nanf("")};
  scan.thetas = {0.0f, static_cast<float>(std::numbers::pi / 2), 1.0f, 2.0f};
  scan.times = {0, 0, 0, 0};
  scan.intensities = {0, 0, 0, 0};
  const auto pts = scan_points(scan, Pose2D{-0.05, 0.0, std::numbers::pi});
  ASSERT_EQ(pts.size(), 2u);  // no return (0) and NaN dropped
  EXPECT_NEAR(pts[0].x, -1.05, 1e-6);
  EXPECT_NEAR(pts[0].y, 0.0, 1e-6);
  EXPECT_NEAR(pts[1].x, -0.05, 1e-6);
  EXPECT_NEAR(pts[1].y, -2.0, 1e-6);
  scan.num_ranges = 9;  // more than the arrays hold: only what is there
  EXPECT_EQ(scan_points(scan, Pose2D{}).size(), 2u);
}

namespace {

// A lidar scan (robot frame) of a closed rectangular room [x0,x1] x [y0,y1] from pose `at`, with noise.
std::vector<Point2> room_scan(const Pose2D& at, Rng& rng, double x0 = -1.0, double x1 = 4.0, double y0 = -0.3,
                              double y1 = 0.3) {
  std::vector<Point2> pts;
  for (int i = 0; i < 360; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 360.0;
    const double dx = std::cos(at.theta + a), dy = std::sin(at.theta + a);
    double t = 1e9;
    if (dx > 1e-9) t = std::min(t, (x1 - at.x) / dx);
    if (dx < -1e-9) t = std::min(t, (x0 - at.x) / dx);
    if (dy > 1e-9) t = std::min(t, (y1 - at.y) / dy);
    if (dy < -1e-9) t = std::min(t, (y0 - at.y) / dy);
    const double r = t + rng.normal(0.0, 0.008);
    pts.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return pts;
}

}  // namespace

TEST(StuckDetector, WheelsTurningWhileScansAndGyroShowNoMotion) {
  Rng rng(3);
  StuckDetector d;
  const Pose2D truth{0.5, 0.0, 0.0};  // pinned in a 2.5 m x 2 m room: the true pose does not move
  const auto room = [&](const Pose2D& at) { return room_scan(at, rng, -1.0, 1.5, -1.0, 1.0); };
  Pose2D odom{};
  int64_t t = 0;
  int64_t detected_at = -1;
  for (int k = 0; k < 200 && detected_at < 0; ++k) {  // 100 Hz odometry at 0.3 m/s, 7 Hz scans
    t += 10'000;
    odom.x += 0.003;
    d.on_odometry(odom, t);
    d.on_gyro(0.001, t);
    if (k % 14 == 0 && d.on_scan(room(truth), t)) detected_at = t;
  }
  ASSERT_GT(detected_at, 0);
  EXPECT_LE(detected_at, 2'000'000);
  EXPECT_EQ(d.detections(), 1);
  EXPECT_TRUE(d.stop_active(detected_at + 1'000'000));
  EXPECT_FALSE(d.stop_active(detected_at + 2'100'000));
  // Wheels spinning in place (odometry turns) while the gyro says no rotation: stuck too.
  StuckDetector spin;
  Pose2D o{};
  bool spun = false;
  for (int k = 0; k < 300 && !spun; ++k) {
    t += 10'000;
    o.theta = wrap_angle(o.theta + 0.01);
    spin.on_odometry(o, t);
    spin.on_gyro(0.0, t);
    if (k % 14 == 0) spun = spin.on_scan(room(truth), t);
  }
  EXPECT_TRUE(spun);
}

TEST(StuckDetector, NoDetectionWhileTheRobotReallyMoves) {
  Rng rng(5);
  // Driving straight down a 0.6 m corridor at 0.15-0.4 m/s, odometry agreeing with the truth (a
  // corridor is where the scans change least).
  for (const double speed : {0.15, 0.4}) {
    StuckDetector d;
    Pose2D pose{0.0, 0.05, 0.0};
    int64_t t = 0;
    for (int k = 0; k < 800; ++k) {
      t += 10'000;
      pose.x += speed * 0.01;
      d.on_odometry(pose, t);
      d.on_gyro(0.0, t);
      if (k % 14 == 0) {
        EXPECT_FALSE(d.on_scan(room_scan(pose, rng, -1.0, 5.0), t)) << speed << " m/s, t " << t;
      }
    }
    EXPECT_EQ(d.detections(), 0);
  }
  // Turning in place, the gyro agreeing.
  StuckDetector d;
  Pose2D pose{0.3, 0.0, 0.0};
  int64_t t = 0;
  for (int k = 0; k < 600; ++k) {
    t += 10'000;
    pose.theta = wrap_angle(pose.theta + 0.015);
    d.on_odometry(pose, t);
    d.on_gyro(1.5, t);
    if (k % 14 == 0) {
      EXPECT_FALSE(d.on_scan(room_scan(pose, rng), t));
    }
  }
  // Standing still (no odometry motion): never stuck.
  StuckDetector still;
  for (int k = 0; k < 600; ++k) {
    t += 10'000;
    still.on_odometry(Pose2D{0.3, 0.0, 0.0}, t);
    if (k % 14 == 0) {
      EXPECT_FALSE(still.on_scan(room_scan(Pose2D{0.3, 0.0, 0.0}, rng), t));
    }
  }
}
