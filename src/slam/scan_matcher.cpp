#include "slam/scan_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace botlab::slam {

namespace {

constexpr double kJumpAngle = 0.035;  // rad (2 deg): a farther heading change is a jump

/// Solves the 3x3 system A x = b (Cramer's rule); false if A is singular.
bool solve3(const double a[9], const double b[3], double x[3]) {
  const double det = a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
                     a[2] * (a[3] * a[7] - a[4] * a[6]);
  if (!(std::abs(det) > 1e-300) || !std::isfinite(det)) return false;
  for (int k = 0; k < 3; ++k) {
    double m[9];
    std::copy(a, a + 9, m);
    for (int r = 0; r < 3; ++r) m[r * 3 + k] = b[r];
    x[k] = (m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
            m[2] * (m[3] * m[7] - m[4] * m[6])) / det;
  }
  return true;
}

}  // namespace

ScanMatcher::ScanMatcher(const ScanMatcherConfig& config) : config_(config) {
  config_.levels = std::clamp(config_.levels, 0, 8);
}

void ScanMatcher::set_field(const ObstacleDistanceField* field, double origin_x, double origin_y, double meters_per_cell) {
  field_ = field;
  origin_x_ = origin_x;
  origin_y_ = origin_y;
  res_ = meters_per_cell;
  lut_.clear();
  if (field_ == nullptr || field_->width() == 0) return;
  const int far_code = field_->far_code();
  lut_.assign(static_cast<size_t>(far_code) + 1, 0.0f);
  const double k = res_ * res_ / (2.0 * config_.sigma * config_.sigma);
  for (int c = 0; c < far_code; ++c) lut_[static_cast<size_t>(c)] = static_cast<float>(std::exp(-k * c));
}

float ScanMatcher::level_value(int level, int x, int y) const {
  if (x < 0 || y < 0 || x >= lw_ || y >= lh_) return 0.0f;
  return grids_[static_cast<size_t>(level)][static_cast<size_t>(y) * static_cast<size_t>(lw_) + static_cast<size_t>(x)];
}

void ScanMatcher::build_local(const std::vector<Point2>& points, const Pose2D& initial) {
  double rmax = 0.0;
  double minx = initial.x, maxx = initial.x, miny = initial.y, maxy = initial.y;
  const double c = std::cos(initial.theta), s = std::sin(initial.theta);
  for (const Point2& p : points) {
    rmax = std::max(rmax, std::hypot(p.x, p.y));
    const double wx = initial.x + c * p.x - s * p.y, wy = initial.y + s * p.x + c * p.y;
    minx = std::min(minx, wx);
    maxx = std::max(maxx, wx);
    miny = std::min(miny, wy);
    maxy = std::max(maxy, wy);
  }
  // Every point over the whole window stays inside: translation, the arc of the rotation, and
  // the coarsest level's block on the high side.
  const double margin = config_.window_xy + rmax * std::min(config_.window_theta, 3.2) + 2.0 * res_;
  const int block = 1 << config_.levels;
  lx0_ = static_cast<int>(std::floor((minx - margin - origin_x_) / res_));
  ly0_ = static_cast<int>(std::floor((miny - margin - origin_y_) / res_));
  const int lx1 = static_cast<int>(std::floor((maxx + margin - origin_x_) / res_)) + block;
  const int ly1 = static_cast<int>(std::floor((maxy + margin - origin_y_) / res_)) + block;
  lw_ = lx1 - lx0_ + 1;
  lh_ = ly1 - ly0_ + 1;
  grids_.resize(static_cast<size_t>(config_.levels) + 1);
  const size_t n = static_cast<size_t>(lw_) * static_cast<size_t>(lh_);
  std::vector<float>& fine = grids_[0];
  fine.assign(n, 0.0f);
  const int fw = field_->width(), fh = field_->height();
  const uint16_t* codes = field_->data();
  for (int y = 0; y < lh_; ++y) {
    const int gy = ly0_ + y;
    if (gy < 0 || gy >= fh) continue;
    const int xa = std::max(0, -lx0_), xb = std::min(lw_, fw - lx0_);
    const uint16_t* row = codes + static_cast<size_t>(gy) * static_cast<size_t>(fw);
    float* out = fine.data() + static_cast<size_t>(y) * static_cast<size_t>(lw_);
    for (int x = xa; x < xb; ++x) out[x] = lut_[row[lx0_ + x]];
  }
  for (int h = 1; h <= config_.levels; ++h) {
    const std::vector<float>& below = grids_[static_cast<size_t>(h) - 1];
    std::vector<float>& g = grids_[static_cast<size_t>(h)];
    g.assign(n, 0.0f);
    const int half = 1 << (h - 1);
    for (int y = 0; y < lh_; ++y) {
      const bool y2 = y + half < lh_;
      const float* r0 = below.data() + static_cast<size_t>(y) * static_cast<size_t>(lw_);
      const float* r1 = y2 ? r0 + static_cast<size_t>(half) * static_cast<size_t>(lw_) : nullptr;
      float* out = g.data() + static_cast<size_t>(y) * static_cast<size_t>(lw_);
      for (int x = 0; x < lw_; ++x) {
        float m = r0[x];
        const bool x2 = x + half < lw_;
        if (x2) m = std::max(m, r0[x + half]);
        if (y2) {
          m = std::max(m, r1[x]);
          if (x2) m = std::max(m, r1[x + half]);
        }
        out[x] = m;
      }
    }
  }
}

float ScanMatcher::block_score(int level, const std::vector<int>& cx, const std::vector<int>& cy, int dx, int dy) const {
  float sum = 0.0f;
  const std::vector<float>& g = grids_[static_cast<size_t>(level)];
  for (size_t i = 0; i < cx.size(); ++i) {
    const int x = cx[i] + dx, y = cy[i] + dy;
    if (x < 0 || y < 0 || x >= lw_ || y >= lh_) continue;
    sum += g[static_cast<size_t>(y) * static_cast<size_t>(lw_) + static_cast<size_t>(x)];
  }
  return sum;
}

double ScanMatcher::bilinear(double u, double v, double* du, double* dv) const {
  // Samples sit at cell centres: continuous coordinate u = cell index + 0.5.
  const double fu = u - 0.5, fv = v - 0.5;
  const int x = static_cast<int>(std::floor(fu)), y = static_cast<int>(std::floor(fv));
  const double ax = fu - x, ay = fv - y;
  const double v00 = level_value(0, x, y), v10 = level_value(0, x + 1, y);
  const double v01 = level_value(0, x, y + 1), v11 = level_value(0, x + 1, y + 1);
  if (du) *du = (1.0 - ay) * (v10 - v00) + ay * (v11 - v01);
  if (dv) *dv = (1.0 - ax) * (v01 - v00) + ax * (v11 - v10);
  return (1.0 - ay) * ((1.0 - ax) * v00 + ax * v10) + ay * ((1.0 - ax) * v01 + ax * v11);
}

double ScanMatcher::score(const std::vector<Point2>& points, const Pose2D& pose) const {
  if (points.empty() || grids_.empty()) return 0.0;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  double sum = 0.0;
  for (const Point2& p : points) {
    const double u = (pose.x + c * p.x - s * p.y - origin_x_) / res_ - lx0_;
    const double v = (pose.y + s * p.x + c * p.y - origin_y_) / res_ - ly0_;
    sum += bilinear(u, v, nullptr, nullptr);
  }
  return sum / static_cast<double>(points.size());
}

void ScanMatcher::refine(const std::vector<Point2>& points, Pose2D& pose, ScanMatchResult& out) const {
  const double inv = 1.0 / res_;
  auto linearise = [&](const Pose2D& q, double h[9], double g[3]) {
    std::fill(h, h + 9, 0.0);
    std::fill(g, g + 3, 0.0);
    const double c = std::cos(q.theta), s = std::sin(q.theta);
    double cost = 0.0;
    for (const Point2& p : points) {
      const double u = (q.x + c * p.x - s * p.y - origin_x_) * inv - lx0_;
      const double v = (q.y + s * p.x + c * p.y - origin_y_) * inv - ly0_;
      double du = 0.0, dv = 0.0;
      const double r = 1.0 - bilinear(u, v, &du, &dv);
      // d(residual)/d(x, y, theta) = -dB/d(u, v) * d(u, v)/d(...)
      const double j[3] = {-du * inv, -dv * inv, -(du * (-s * p.x - c * p.y) + dv * (c * p.x - s * p.y)) * inv};
      for (int a = 0; a < 3; ++a) {
        g[a] += j[a] * r;
        for (int b = 0; b < 3; ++b) h[a * 3 + b] += j[a] * j[b];
      }
      cost += r * r;
    }
    return cost;
  };
  double h[9], g[3];
  double cost = linearise(pose, h, g);
  double lambda = 1e-3;
  for (int it = 0; it < config_.refine_iterations; ++it) {
    double a[9];
    std::copy(h, h + 9, a);
    for (int k = 0; k < 3; ++k) a[k * 4] += lambda * (h[k * 4] + 1e-9);
    const double b[3] = {-g[0], -g[1], -g[2]};
    double d[3];
    if (!solve3(a, b, d)) break;
    // Never leave the basin the exhaustive search found: at most a cell and a degree per step.
    const double step = std::hypot(d[0], d[1]);
    if (step > res_) {
      d[0] *= res_ / step;
      d[1] *= res_ / step;
    }
    d[2] = std::clamp(d[2], -0.0175, 0.0175);
    const Pose2D trial{pose.x + d[0], pose.y + d[1], wrap_angle(pose.theta + d[2])};
    double th[9], tg[3];
    const double tcost = linearise(trial, th, tg);
    if (tcost < cost) {
      pose = trial;
      cost = tcost;
      std::copy(th, th + 9, h);
      std::copy(tg, tg + 3, g);
      lambda = std::max(1e-6, lambda * 0.3);
      if (std::hypot(d[0], d[1]) < 1e-4 * res_ && std::abs(d[2]) < 1e-6) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e6) break;
    }
  }
  const double n = static_cast<double>(points.size());
  for (int k = 0; k < 9; ++k) out.information[k] = h[k] / n;
}

Pose2D ScanMatcher::refine_pose(const std::vector<Point2>& points, const Pose2D& pose) const {
  if (points.empty() || grids_.empty()) return pose;
  Pose2D refined = pose;
  ScanMatchResult tmp;
  refine(points, refined, tmp);
  return score(points, refined) >= score(points, pose) ? refined : pose;
}

ScanMatchResult ScanMatcher::match(const std::vector<Point2>& points, const Pose2D& initial) {
  ScanMatchResult out;
  out.pose = initial;
  if (points.empty() || field_ == nullptr || lut_.empty()) return out;
  build_local(points, initial);
  out.initial_score = score(points, initial);

  double rmax = res_;
  for (const Point2& p : points) rmax = std::max(rmax, std::hypot(p.x, p.y));
  double step = config_.angle_step;
  if (!(step > 0.0)) step = std::acos(std::max(-1.0, 1.0 - res_ * res_ / (2.0 * rmax * rmax)));
  const int na = config_.window_theta > 0.0 ? static_cast<int>(std::ceil(config_.window_theta / step)) : 0;
  const int nxy = static_cast<int>(std::ceil(config_.window_xy / res_));
  const int top = config_.levels;
  const int block = 1 << top;
  const size_t np = points.size();

  // Discretised points for every heading.
  const int angles = 2 * na + 1;
  std::vector<std::vector<int>> cxs(static_cast<size_t>(angles)), cys(static_cast<size_t>(angles));
  for (int j = 0; j < angles; ++j) {
    const double th = initial.theta + (j - na) * step;
    const double c = std::cos(th), s = std::sin(th);
    auto& cx = cxs[static_cast<size_t>(j)];
    auto& cy = cys[static_cast<size_t>(j)];
    cx.resize(np);
    cy.resize(np);
    for (size_t i = 0; i < np; ++i) {
      cx[i] = static_cast<int>(std::floor((initial.x + c * points[i].x - s * points[i].y - origin_x_) / res_)) - lx0_;
      cy[i] = static_cast<int>(std::floor((initial.y + s * points[i].x + c * points[i].y - origin_y_) / res_)) - ly0_;
    }
  }

  // Branch and bound: depth first, children in order of their bounds.
  const float min_sum = static_cast<float>(config_.min_score * static_cast<double>(np));
  float best = min_sum;
  Candidate best_c{-1.0f, na, 0, 0};
  bool found = false;
  struct Node {
    Candidate c;
    int level;
  };
  std::vector<Candidate> roots;
  for (int j = 0; j < angles; ++j) {
    for (int dy = -nxy; dy <= nxy; dy += block) {
      for (int dx = -nxy; dx <= nxy; dx += block) {
        roots.push_back({block_score(top, cxs[static_cast<size_t>(j)], cys[static_cast<size_t>(j)], dx, dy), j, dx, dy});
        ++out.evaluated;
      }
    }
  }
  std::sort(roots.begin(), roots.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  std::vector<Node> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, top});
  while (!stack.empty()) {
    const Node node = stack.back();
    stack.pop_back();
    if (!(node.c.score > best)) continue;
    if (node.level == 0) {
      best = node.c.score;
      best_c = node.c;
      found = true;
      continue;
    }
    const int h = node.level - 1;
    const int half = 1 << h;
    Candidate kids[4];
    int nk = 0;
    for (int oy = 0; oy < 2; ++oy) {
      for (int ox = 0; ox < 2; ++ox) {
        const int dx = node.c.dx + ox * half, dy = node.c.dy + oy * half;
        if (dx > nxy || dy > nxy) continue;
        const auto& cx = cxs[static_cast<size_t>(node.c.angle)];
        const auto& cy = cys[static_cast<size_t>(node.c.angle)];
        kids[nk++] = {block_score(h, cx, cy, dx, dy), node.c.angle, dx, dy};
        ++out.evaluated;
      }
    }
    // Ascending by bound (insertion sort of at most four), so the best child is popped first.
    for (int k = 1; k < nk; ++k) {
      for (int q = k; q > 0 && kids[q].score < kids[q - 1].score; --q) std::swap(kids[q], kids[q - 1]);
    }
    for (int k = 0; k < nk; ++k) {
      if (kids[k].score > best) stack.push_back({kids[k], h});
    }
  }
  // The prior: poses within the likelihood's width (sigma, 2 deg) of the prediction are its basin.
  // The best of the basin (the prediction, its refinement, the search's result if it lies there)
  // stands unless the search's result lies outside and beats it by jump_margin. A refinement that
  // wandered out of the basin is not taken: in a corridor it slides towards the mapped part.
  const auto in_basin = [&](const Pose2D& p) {
    return std::hypot(p.x - initial.x, p.y - initial.y) <= config_.sigma &&
           std::abs(angle_diff(p.theta, initial.theta)) <= kJumpAngle;
  };
  Pose2D pose = initial;
  double best_score = out.initial_score;
  ScanMatchResult tmp;
  {
    Pose2D local = initial;
    ScanMatchResult local_info;
    refine(points, local, local_info);
    const double local_score = score(points, local);
    tmp = local_info;  // the information at the prediction's refinement, also when not taken
    if (in_basin(local) && local_score > best_score) {
      pose = local;
      best_score = local_score;
    }
  }
  if (found) {
    Pose2D searched{initial.x + best_c.dx * res_, initial.y + best_c.dy * res_,
                    wrap_angle(initial.theta + (best_c.angle - na) * step)};
    const double coarse_score = score(points, searched);
    ScanMatchResult searched_info;
    Pose2D refined = searched;
    refine(points, refined, searched_info);
    double searched_score = score(points, refined);
    if (searched_score < coarse_score) {
      refined = searched;
      searched_score = coarse_score;
    }
    const double needed = best_score + (in_basin(refined) ? 0.0 : config_.jump_margin);
    if (searched_score > needed) {
      pose = refined;
      best_score = searched_score;
      tmp = searched_info;
    }
  }
  if (best_score < config_.min_score) {
    out.score = out.initial_score;
    return out;
  }
  out.score = best_score;
  std::copy(tmp.information, tmp.information + 9, out.information);
  out.pose = pose;
  out.found = true;
  // Position block of the information: eigenvalues and the weak direction.
  const double a = out.information[0], b = out.information[1], d = out.information[4];
  const double mean = 0.5 * (a + d), dev = std::sqrt(0.25 * (a - d) * (a - d) + b * b);
  const double lmax = mean + dev, lmin = mean - dev;
  out.information_ratio = lmax > 1e-12 ? std::max(0.0, lmin) / lmax : 0.0;
  double wx = b, wy = lmin - a;
  if (std::hypot(wx, wy) < 1e-12) {
    wx = lmin - d;
    wy = b;
  }
  if (std::hypot(wx, wy) < 1e-12) {
    wx = a <= d ? 1.0 : 0.0;
    wy = a <= d ? 0.0 : 1.0;
  }
  const double wn = std::hypot(wx, wy);
  out.weak_x = wx / wn;
  out.weak_y = wy / wn;
  out.degenerate = out.information_ratio < config_.min_information_ratio;
  return out;
}

}  // namespace botlab::slam
