#include "sim/square_figures.hpp"

#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/channels.hpp"
#include "common/conversions.hpp"
#include "common/grid_image.hpp"
#include "common/lcm_log.hpp"
#include "common/segment.hpp"

namespace botlab::sim {

namespace {

constexpr double kCornerMargin = 0.3;

double point_polyline_distance(const Point2& p, const std::vector<Point2>& line) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    best = std::min(best, point_segment_distance(p, line[i], line[i + 1]));
  }
  if (line.size() == 1) best = std::hypot(line[0].x - p.x, line[0].y - p.y);
  return best;
}

std::vector<Point2> corners_of(const Pose2D& start, double side) {
  std::vector<Point2> out;
  const double cx[4] = {0.0, side, side, 0.0}, cy[4] = {0.0, 0.0, side, side};
  for (int k = 0; k < 4; ++k) {
    const Pose2D c = compose(start, Pose2D{cx[k], cy[k], 0.0});
    out.push_back({c.x, c.y});
  }
  return out;
}

// Splits a trace into loops by the angle swept around the square's centre.
std::vector<std::vector<Point2>> split_loops(const std::vector<StampedPose>& trace, const Pose2D& start, double side,
                                             int* complete = nullptr) {
  std::vector<std::vector<Point2>> loops;
  const Pose2D centre = compose(start, Pose2D{0.5 * side, 0.5 * side, 0.0});
  double prev = 0.0, swept = 0.0;
  bool first = true;
  bool moved = false;
  for (const StampedPose& s : trace) {
    if (!moved) {
      if (distance(s.pose, start) < 0.02) continue;  // still at the start
      moved = true;
    }
    const double a = std::atan2(s.pose.y - centre.y, s.pose.x - centre.x);
    if (!first) swept += angle_diff(a, prev);
    first = false;
    prev = a;
    const int k = static_cast<int>(std::floor(swept / (2.0 * std::numbers::pi)));
    if (k < 0) continue;
    while (static_cast<int>(loops.size()) <= k) loops.emplace_back();
    loops[static_cast<size_t>(k)].push_back({s.pose.x, s.pose.y});
  }
  // A loop counts as complete once the trace has swept (nearly) all the way round: the robot
  // may stop a little short of its start when the target tolerance is met.
  if (complete) *complete = std::min(static_cast<int>(loops.size()),
                                     static_cast<int>(std::floor((swept + 0.35) / (2.0 * std::numbers::pi))));
  return loops;
}

double max_loop_distance(const std::vector<std::vector<Point2>>& loops, int complete, const Point2* exclude_near) {
  double worst = 0.0;
  for (int i = 0; i < complete; ++i) {
    for (int j = 0; j < complete; ++j) {
      if (i == j) continue;
      for (const Point2& p : loops[static_cast<size_t>(i)]) {
        if (exclude_near && std::hypot(p.x - exclude_near->x, p.y - exclude_near->y) < kCornerMargin) continue;
        worst = std::max(worst, point_polyline_distance(p, loops[static_cast<size_t>(j)]));
      }
    }
  }
  return worst;
}

struct Stats {
  double mean = 0, stddev = 0, min = 0, max = 0;
};
Stats stats_of(const std::vector<double>& v) {
  Stats s;
  if (v.empty()) return s;
  double sum = 0, sum2 = 0;
  s.min = s.max = v.front();
  for (double x : v) {
    sum += x;
    sum2 += x * x;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
  }
  const double n = static_cast<double>(v.size());
  s.mean = sum / n;
  s.stddev = std::sqrt(std::max(0.0, sum2 / n - s.mean * s.mean));
  return s;
}

// Odometry position at `utime` (nearest sample; the trace is sorted by time).
const StampedPose* nearest(const std::vector<StampedPose>& trace, int64_t utime) {
  if (trace.empty()) return nullptr;
  auto it = std::lower_bound(trace.begin(), trace.end(), utime,
                             [](const StampedPose& s, int64_t t) { return s.utime < t; });
  if (it == trace.end()) return &trace.back();
  if (it != trace.begin() && utime - std::prev(it)->utime < it->utime - utime) --it;
  return &*it;
}

bool on_straight(const Pose2D& p, const std::vector<Point2>& corners) {
  for (const Point2& c : corners) {
    if (std::hypot(p.x - c.x, p.y - c.y) < kCornerMargin) return false;
  }
  return true;
}

// True speed from TRUE_POSE differences over about 50 ms.
std::vector<TimedValue> true_speed(const std::vector<StampedPose>& truth) {
  std::vector<TimedValue> out;
  for (size_t i = 5; i < truth.size(); ++i) {
    const StampedPose& a = truth[i - 5];
    const StampedPose& b = truth[i];
    const double dt = static_cast<double>(b.utime - a.utime) * 1e-6;
    if (dt <= 0.0) continue;
    out.push_back({(a.utime + b.utime) / 2, distance(a.pose, b.pose) / dt});
  }
  return out;
}

}  // namespace

SquareTraces read_square_traces(const std::string& log_path) {
  SquareTraces t;
  LogReader reader(log_path);
  while (auto ev = reader.next()) {
    if (ev->channel == channels::kTruePose || ev->channel == channels::kOdometry) {
      const auto p = ev->decode<mbot_lcm_msgs::pose2D_t>();
      if (!p || !std::isfinite(p->x) || !std::isfinite(p->y) || !std::isfinite(p->theta)) {
        ++t.undecodable;
        continue;
      }
      (ev->channel == channels::kTruePose ? t.truth : t.odometry).push_back(stamped(*p));
    } else if (ev->channel == channels::kVel || ev->channel == channels::kVelCmd) {
      const auto v = ev->decode<mbot_lcm_msgs::twist2D_t>();
      if (!v || !std::isfinite(v->vx)) {
        ++t.undecodable;
        continue;
      }
      (ev->channel == channels::kVel ? t.speed : t.command).push_back({v->utime, v->vx});
    }
  }
  t.truncated = reader.truncated();
  return t;
}

SquareFigures analyse_square(const SquareTraces& traces, const Pose2D& start, double side) {
  SquareFigures f;
  int odom_complete = 0;
  const auto true_loops = split_loops(traces.truth, start, side, &f.loops);
  const auto odom_loops = split_loops(traces.odometry, start, side, &odom_complete);
  const Point2 s0{start.x, start.y};
  f.max_loop_distance_true = max_loop_distance(true_loops, f.loops, nullptr);
  f.max_loop_distance_true_steady = max_loop_distance(true_loops, f.loops, &s0);
  f.max_loop_distance_odometry = max_loop_distance(odom_loops, odom_complete, nullptr);

  const std::vector<Point2> corners = corners_of(start, side);
  const int64_t t_end = traces.odometry.empty() ? 0 : traces.odometry.back().utime;
  auto straight_at = [&](int64_t utime) {
    const StampedPose* o = nearest(traces.odometry, utime);
    // The controller is done once it stops at the start: the last straight is up to there.
    return o != nullptr && utime < t_end && on_straight(o->pose, corners);
  };
  std::vector<double> measured, truth;
  for (const TimedValue& v : traces.speed) {
    if (straight_at(v.utime)) measured.push_back(v.value);
  }
  for (const TimedValue& v : true_speed(traces.truth)) {
    if (straight_at(v.utime)) truth.push_back(v.value);
  }
  f.straight_samples = static_cast<int>(measured.size());
  const Stats m = stats_of(measured), t = stats_of(truth);
  f.speed_mean = m.mean;
  f.speed_std = m.stddev;
  f.speed_min = m.min;
  f.speed_max = m.max;
  f.true_speed_mean = t.mean;
  f.true_speed_std = t.stddev;
  f.true_speed_min = t.min;
  f.true_speed_max = t.max;
  return f;
}

void plot_square_figures(const SquareTraces& traces, const Pose2D& start, double side, const std::string& fig2_png,
                         const std::string& fig3_png) {
  viz::LinePlot fig2("Fig. 2: pose while driving the square (TRUE_POSE per loop, odometry)", "x (m)", "y (m)");
  fig2.set_equal_aspect(true);
  const viz::Color colors[] = {viz::kBlue, viz::kOrange, viz::kGreen, viz::kRed, viz::kBlack};
  const auto loops = split_loops(traces.truth, start, side);
  for (size_t k = 0; k < loops.size(); ++k) {
    std::vector<double> x, y;
    for (const Point2& p : loops[k]) {
      x.push_back(p.x);
      y.push_back(p.y);
    }
    fig2.add_series("true loop " + std::to_string(k + 1), x, y, colors[std::min<size_t>(k, 4)]);
  }
  std::vector<double> ox, oy;
  for (const StampedPose& s : traces.odometry) {
    ox.push_back(s.pose.x);
    oy.push_back(s.pose.y);
  }
  fig2.add_series("odometry", ox, oy, viz::kPurple);
  fig2.save(fig2_png);

  viz::LinePlot fig3("Fig. 3: speed while driving the square", "time (s)", "speed (m/s)");
  const int64_t t0 = !traces.truth.empty() ? traces.truth.front().utime : 0;
  auto series = [t0](const std::vector<TimedValue>& v, std::vector<double>& x, std::vector<double>& y) {
    for (const TimedValue& s : v) {
      x.push_back(static_cast<double>(s.utime - t0) * 1e-6);
      y.push_back(s.value);
    }
  };
  std::vector<double> x1, y1, x2, y2, x3, y3;
  series(traces.speed, x1, y1);
  series(true_speed(traces.truth), x2, y2);
  series(traces.command, x3, y3);
  fig3.add_series("MBOT_VEL vx (measured)", x1, y1, viz::kBlue);
  fig3.add_series("true speed", x2, y2, viz::kOrange);
  fig3.add_series("MBOT_VEL_CMD vx", x3, y3, viz::kGreen);
  fig3.save(fig3_png);
}

}  // namespace botlab::sim
