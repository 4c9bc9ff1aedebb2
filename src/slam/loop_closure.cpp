#include "slam/loop_closure.hpp"

#include <algorithm>
#include <cmath>

#include "common/time.hpp"

namespace botlab::slam {
namespace {

Point2 transform(const Pose2D& p, const Point2& q) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return {p.x + c * q.x - s * q.y, p.y + s * q.x + c * q.y};
}

/// Appends `rays` moved by `p` (into a node's frame, or out of it into the world) to `out`.
void append_transformed(const Pose2D& p, const std::vector<AdjustedRay>& rays, std::vector<AdjustedRay>& out) {
  out.reserve(out.size() + rays.size());
  for (const AdjustedRay& r : rays) out.push_back({transform(p, r.origin), transform(p, r.end), r.hit});
}

}  // namespace

ScanGraph::ScanGraph(const PoseGraphParams& params, const ScanMatcherConfig& matcher, double meters_per_cell,
                     int search_range)
    : params_(params), matcher_config_(matcher), res_(meters_per_cell), search_range_(std::max(1, search_range)) {
  matcher_config_.jump_margin = 0.0;  // the graph wants the window's best
}

void ScanGraph::clear() {
  graph_.clear();
  nodes_.clear();
  counters_ = ScanGraphCounters{};
}

ScanMatchResult ScanGraph::match_submap(const std::vector<size_t>& members, const std::vector<Point2>& points,
                                        const Pose2D& initial, double window_xy, double window_theta) {
  // The members' points in the world, drawn as obstacles into a grid around them and the scan.
  ScanMatchResult none;
  none.pose = initial;
  submap_points_.clear();
  for (size_t m : members) {
    for (const Point2& q : nodes_[m].points) submap_points_.push_back(transform(graph_.nodes()[m], q));
  }
  if (submap_points_.empty() || points.empty()) return none;
  double x0 = initial.x, x1 = initial.x, y0 = initial.y, y1 = initial.y;
  for (const Point2& w : submap_points_) {
    x0 = std::min(x0, w.x);
    x1 = std::max(x1, w.x);
    y0 = std::min(y0, w.y);
    y1 = std::max(y1, w.y);
  }
  const double margin = (search_range_ + 2) * res_ + window_xy;
  const int w = static_cast<int>(std::ceil((x1 - x0 + 2 * margin) / res_));
  const int h = static_cast<int>(std::ceil((y1 - y0 + 2 * margin) / res_));
  if (static_cast<int64_t>(w) * h > OccupancyGrid::kMaxCells) return none;
  const double ox = std::floor((x0 - margin) / res_) * res_, oy = std::floor((y0 - margin) / res_) * res_;
  if (submap_.width() != w || submap_.height() != h || submap_.origin_x() != ox || submap_.origin_y() != oy) {
    submap_ = OccupancyGrid(w, h, res_, ox, oy);
  } else {
    std::fill(submap_.cells().begin(), submap_.cells().end(), int8_t{0});
  }
  for (const Point2& wpt : submap_points_) {
    const Cell c = submap_.world_to_cell(wpt.x, wpt.y);
    if (submap_.in_bounds(c)) submap_(c.x, c.y) = 100;
  }
  field_.compute(submap_, 50, search_range_);
  ScanMatcherConfig cfg = matcher_config_;
  cfg.window_xy = window_xy;
  cfg.window_theta = window_theta;
  ScanMatcher matcher(cfg);
  matcher.set_field(&field_, submap_.origin_x(), submap_.origin_y(), res_);
  return matcher.match(points, initial);
}

bool ScanGraph::add_node(int64_t utime, const Pose2D& front_pose, const std::vector<AdjustedRay>& world_rays) {
  const size_t i = nodes_.size();
  Node node;
  node.utime = utime;
  append_transformed(inverse(front_pose), world_rays, node.rays);
  for (const AdjustedRay& r : node.rays) {
    if (r.hit) node.points.push_back(r.end);
  }
  Pose2D initial = front_pose;
  if (i > 0) {
    const Pose2D& prev = graph_.nodes()[i - 1];
    initial = compose(prev, relative(front_prev_, front_pose));
    node.path = nodes_[i - 1].path + std::hypot(front_pose.x - front_prev_.x, front_pose.y - front_prev_.y);
  }
  nodes_.push_back(std::move(node));
  front_prev_ = front_pose;
  ++counters_.nodes;
  if (i == 0) {
    graph_.add_node(initial);
    return false;
  }
  // The chain edge: the scan against the few nodes before it.
  const Stopwatch chain_watch;
  std::vector<size_t> members;
  for (size_t k = i - std::min(i, static_cast<size_t>(std::max(1, params_.chain_submap_nodes))); k < i; ++k) members.push_back(k);
  const ScanMatchResult m = match_submap(members, nodes_[i].points, initial, params_.chain_window_xy, params_.chain_window_theta);
  Pose2D pose = initial;
  if (m.good()) {
    pose = m.pose;
    ++counters_.chain_matched;
  } else {
    ++counters_.chain_unmatched;
  }
  graph_.add_node(pose);
  graph_.add_edge({static_cast<int>(i - 1), static_cast<int>(i), relative(graph_.nodes()[i - 1], pose),
                   params_.chain_sigma_xy, params_.chain_sigma_theta, false});
  counters_.chain_seconds += chain_watch.elapsed_seconds();
  if (params_.loop_every <= 0 || i % static_cast<size_t>(params_.loop_every) != 0) return false;
  if (!search_loops(i)) return false;
  const Stopwatch optimise_watch;
  PoseGraphOptions options;
  options.huber_scale = params_.huber_scale;
  const PoseGraphSummary s = graph_.optimize(options);
  counters_.optimise_seconds += optimise_watch.elapsed_seconds();
  ++counters_.optimisations;
  if (!s.usable || s.max_shift <= params_.rerender_shift) return false;
  ++counters_.rerenders;
  return true;
}

bool ScanGraph::search_loops(size_t i) {
  const Stopwatch watch;
  ++counters_.loop_searches;
  const Pose2D& here = graph_.nodes()[i];
  struct Candidate {
    double distance;
    size_t node;
  };
  std::vector<Candidate> candidates;
  for (size_t j = 0; j < i; ++j) {
    if (nodes_[i].path - nodes_[j].path < params_.loop_min_path) break;  // paths only grow
    const Pose2D& p = graph_.nodes()[j];
    const double d = std::hypot(p.x - here.x, p.y - here.y);
    if (d <= params_.loop_search_radius) candidates.push_back({d, j});
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  const size_t half = static_cast<size_t>(std::max(0, params_.loop_submap_nodes));
  std::vector<size_t> tried;
  bool closed = false;
  for (const Candidate& c : candidates) {
    if (static_cast<int>(tried.size()) >= params_.loop_candidates) break;
    bool near_tried = false;
    for (size_t t : tried) near_tried = near_tried || (t > c.node ? t - c.node : c.node - t) <= 2 * half;
    if (near_tried) continue;
    tried.push_back(c.node);
    ++counters_.loop_tries;
    std::vector<size_t> members;
    for (size_t k = c.node - std::min(c.node, half); k <= c.node + half && k < i; ++k) {
      if (nodes_[i].path - nodes_[k].path >= params_.loop_min_path) members.push_back(k);
    }
    const ScanMatchResult m = match_submap(members, nodes_[i].points, here, params_.loop_window_xy, params_.loop_window_theta);
    if (!m.good() || m.score < params_.loop_min_score) continue;
    graph_.add_edge({static_cast<int>(c.node), static_cast<int>(i), relative(graph_.nodes()[c.node], m.pose),
                     params_.loop_sigma_xy, params_.loop_sigma_theta, true});
    ++counters_.loop_closures;
    closed = true;
  }
  counters_.loop_seconds += watch.elapsed_seconds();
  return closed;
}

void ScanGraph::add_rays(const std::vector<AdjustedRay>& world_rays) {
  if (nodes_.empty()) return;
  // The rays were mapped at the front end's pose: into the node's frame through that pose.
  append_transformed(inverse(front_prev_), world_rays, nodes_.back().rays);
}

std::vector<StampedPose> ScanGraph::trajectory() const {
  std::vector<StampedPose> out;
  out.reserve(nodes_.size());
  for (size_t i = 0; i < nodes_.size(); ++i) out.push_back({nodes_[i].utime, graph_.nodes()[i]});
  return out;
}

void ScanGraph::rays_in_world(size_t node, std::vector<AdjustedRay>& out) const {
  out.clear();
  if (node >= nodes_.size()) return;
  append_transformed(graph_.nodes()[node], nodes_[node].rays, out);
}

Pose2D ScanGraph::correction(const Pose2D& front_pose) const {
  if (nodes_.empty()) return front_pose;
  return compose(graph_.nodes().back(), relative(front_prev_, front_pose));
}

void ScanGraph::front_end_corrected() {
  if (nodes_.empty()) return;
  front_prev_ = graph_.nodes().back();
}

}  // namespace botlab::slam
