#include "slam/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/pose_buffer.hpp"
#include "common/time.hpp"

namespace botlab::slam {

ErrorStats error_stats(const std::vector<double>& errors) {
  ErrorStats s;
  s.count = static_cast<int>(errors.size());
  if (errors.empty()) return s;
  double sum = 0, sum2 = 0;
  for (double e : errors) {
    sum += e;
    sum2 += e * e;
    s.max = std::max(s.max, e);
  }
  s.mean = sum / s.count;
  s.rms = std::sqrt(sum2 / s.count);
  s.stddev = std::sqrt(std::max(0.0, sum2 / s.count - s.mean * s.mean));
  return s;
}


PoseErrorReport pose_error(const std::vector<StampedPose>& estimate, const std::vector<StampedPose>& reference,
                           int64_t max_gap_us) {
  PoseErrorReport r;
  const PoseBuffer truth = PoseBuffer::from(reference);
  for (const StampedPose& e : estimate) {
    const auto ref = truth.between(e.utime, max_gap_us);
    if (!ref) {
      ++r.unmatched;
      continue;
    }
    r.times.push_back(e.utime * 1e-6);
    r.translation_errors.push_back(distance(e.pose, *ref));
    r.rotation_errors.push_back(std::abs(angle_diff(e.pose.theta, ref->theta)));
  }
  r.translation = error_stats(r.translation_errors);
  r.rotation = error_stats(r.rotation_errors);
  return r;
}

std::vector<StampedPose> align_first_pose(const std::vector<StampedPose>& trajectory,
                                          const std::vector<StampedPose>& reference, int64_t max_gap_us) {
  const PoseBuffer truth = PoseBuffer::from(reference);
  for (const StampedPose& e : trajectory) {
    const auto ref = truth.between(e.utime, max_gap_us);
    if (!ref) continue;
    const Pose2D correction = compose(*ref, inverse(e.pose));
    std::vector<StampedPose> out;
    out.reserve(trajectory.size());
    for (const StampedPose& p : trajectory) out.push_back({p.utime, compose(correction, p.pose)});
    return out;
  }
  return trajectory;
}

std::vector<StampedPose> align_least_squares(const std::vector<StampedPose>& trajectory,
                                             const std::vector<StampedPose>& reference, int64_t max_gap_us) {
  std::vector<Point2> a, b;  // estimate, reference
  const PoseBuffer truth = PoseBuffer::from(reference);
  for (const StampedPose& e : trajectory) {
    const auto ref = truth.between(e.utime, max_gap_us);
    if (!ref) continue;
    a.push_back({e.pose.x, e.pose.y});
    b.push_back({ref->x, ref->y});
  }
  if (a.empty()) return trajectory;
  double ax = 0, ay = 0, bx = 0, by = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ax += a[i].x;
    ay += a[i].y;
    bx += b[i].x;
    by += b[i].y;
  }
  const double n = static_cast<double>(a.size());
  ax /= n;
  ay /= n;
  bx /= n;
  by /= n;
  double sxx = 0, sxy = 0;  // sum of dot and cross products of the centred pairs
  for (size_t i = 0; i < a.size(); ++i) {
    const double px = a[i].x - ax, py = a[i].y - ay, qx = b[i].x - bx, qy = b[i].y - by;
    sxx += px * qx + py * qy;
    sxy += px * qy - py * qx;
  }
  const double rot = (a.size() > 1 && (sxx != 0.0 || sxy != 0.0)) ? std::atan2(sxy, sxx) : 0.0;
  const double c = std::cos(rot), s = std::sin(rot);
  const Pose2D correction{bx - (c * ax - s * ay), by - (s * ax + c * ay), rot};
  std::vector<StampedPose> out;
  out.reserve(trajectory.size());
  for (const StampedPose& p : trajectory) out.push_back({p.utime, compose(correction, p.pose)});
  return out;
}

std::vector<Relation> parse_relations(const std::string& text, int* malformed) {
  std::vector<Relation> out;
  std::istringstream in(text);
  std::string line;
  int bad = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    Relation r;
    double z, roll, pitch, yaw;
    if (std::sscanf(line.c_str(), "%lf %lf %lf %lf %lf %lf %lf %lf", &r.t1, &r.t2, &r.delta.x, &r.delta.y, &z, &roll,
                    &pitch, &yaw) != 8 ||
        !std::isfinite(r.t1) || !std::isfinite(r.t2) || !std::isfinite(r.delta.x) || !std::isfinite(r.delta.y) ||
        !std::isfinite(yaw)) {
      ++bad;
      continue;
    }
    r.delta.theta = wrap_angle(yaw);
    out.push_back(r);
  }
  if (malformed != nullptr) *malformed = bad;
  return out;
}

RelationErrorReport relation_error(const std::vector<StampedPose>& estimate, const std::vector<Relation>& relations,
                                   double tolerance_s) {
  RelationErrorReport r;
  const auto tol = static_cast<int64_t>(tolerance_s * 1e6);
  const PoseBuffer poses = PoseBuffer::from(estimate);
  auto lookup = [&](double t, Pose2D& out) {
    const auto p = poses.nearest(static_cast<int64_t>(std::llround(t * 1e6)), tol);
    if (p) out = *p;
    return p.has_value();
  };
  std::vector<double> te, re;
  for (const Relation& rel : relations) {
    Pose2D a, b;
    if (!lookup(rel.t1, a) || !lookup(rel.t2, b)) {
      ++r.skipped;
      continue;
    }
    const Pose2D est = relative(a, b);
    const Pose2D err = relative(rel.delta, est);
    te.push_back(std::hypot(err.x, err.y));
    re.push_back(std::abs(err.theta));
  }
  r.used = static_cast<int>(te.size());
  r.translation = error_stats(te);
  r.rotation = error_stats(re);
  return r;
}

MapQuality map_quality(const OccupancyGrid& est, const OccupancyGrid& truth, int thr) {
  MapQuality q;
  auto truth_value = [&](double x, double y, int8_t& v) {
    const Cell c = truth.world_to_cell(x, y);
    if (!truth.in_bounds(c)) return false;
    v = truth.at(c);
    return true;
  };
  auto truth_occupied_near = [&](double x, double y) {
    const double s = est.meters_per_cell();
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        int8_t v;
        if (truth_value(x + dx * s, y + dy * s, v) && v > thr) return true;
      }
    return false;
  };
  int64_t tp = 0, free_ok = 0;
  for (int y = 0; y < est.height(); ++y) {
    for (int x = 0; x < est.width(); ++x) {
      const int8_t v = est(x, y);
      const Point2 c = est.cell_center(x, y);
      if (v > thr) {
        ++q.estimated_occupied;
        tp += truth_occupied_near(c.x, c.y);
      }
      int8_t tv;
      if (v != 0 && truth_value(c.x, c.y, tv) && tv < 0) {
        ++q.compared_free;
        free_ok += v < 0;
      }
    }
  }
  // Recall over the truth's observable obstacle cells.
  int64_t found = 0;
  const double s = truth.meters_per_cell();
  auto est_at = [&](double wx, double wy, int8_t& v) {
    const Cell c = est.world_to_cell(wx, wy);
    if (!est.in_bounds(c)) return false;
    v = est.at(c);
    return true;
  };
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) {
      if (truth(x, y) <= thr) continue;
      bool borders_free = false;
      for (int dy = -1; dy <= 1 && !borders_free; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (truth.in_bounds(x + dx, y + dy) && truth(x + dx, y + dy) < 0) borders_free = true;
      if (!borders_free) continue;
      const Point2 c = truth.cell_center(x, y);
      bool observed = false, hit = false;
      // One cell of tolerance, in the finer of the two resolutions' terms: check the estimate
      // within one truth cell around this cell's centre.
      const double step = std::min(s, est.meters_per_cell());
      const int k = static_cast<int>(std::ceil(s / step));
      for (int dy = -k; dy <= k; ++dy)
        for (int dx = -k; dx <= k; ++dx) {
          int8_t v;
          if (!est_at(c.x + dx * step, c.y + dy * step, v)) continue;
          observed |= v != 0;
          hit |= v > thr;
        }
      if (!observed) continue;
      ++q.true_observable;
      found += hit;
    }
  }
  q.precision = q.estimated_occupied > 0 ? double(tp) / q.estimated_occupied : 0.0;
  q.recall = q.true_observable > 0 ? double(found) / q.true_observable : 0.0;
  q.free_agreement = q.compared_free > 0 ? double(free_ok) / q.compared_free : 0.0;
  return q;
}

std::string to_tum(const std::vector<StampedPose>& trajectory) {
  std::string out;
  char line[256];
  for (const StampedPose& p : trajectory) {
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", p.utime * 1e-6, p.pose.x, p.pose.y,
                  std::sin(p.pose.theta / 2), std::cos(p.pose.theta / 2));
    out += line;
  }
  return out;
}

std::vector<StampedPose> parse_tum(const std::string& text, int* malformed) {
  std::vector<StampedPose> out;
  std::istringstream in(text);
  std::string line;
  int bad = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    double t, x, y, z, qx, qy, qz, qw;
    if (std::sscanf(line.c_str(), "%lf %lf %lf %lf %lf %lf %lf %lf", &t, &x, &y, &z, &qx, &qy, &qz, &qw) != 8 ||
        !std::isfinite(t) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(qz) || !std::isfinite(qw)) {
      ++bad;
      continue;
    }
    const double yaw = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
    const auto ut = static_cast<int64_t>(std::llround(t * 1e6));
    if (!out.empty() && ut <= out.back().utime) {
      ++bad;
      continue;
    }
    out.push_back({ut, {x, y, yaw}});
  }
  if (malformed != nullptr) *malformed = bad;
  return out;
}

}  // namespace botlab::slam
