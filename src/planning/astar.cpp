#include "planning/astar.hpp"

#include <cmath>
#include <fmt/format.h>

namespace botlab::planning {

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kInvalidInput: return "invalid input";
    case PlanStatus::kStartOutsideMap: return "start outside the map";
    case PlanStatus::kGoalOutsideMap: return "goal outside the map";
    case PlanStatus::kStartInObstacle: return "start in or too close to an obstacle";
    case PlanStatus::kGoalInObstacle: return "goal in or too close to an obstacle";
    case PlanStatus::kNoPath: return "no path";
  }
  return "unknown";
}

std::vector<Cell> prune_collinear(const std::vector<Cell>& cells) {
  if (cells.size() <= 2) {
    return cells;
  }
  std::vector<Cell> out;
  out.push_back(cells.front());
  for (size_t i = 1; i + 1 < cells.size(); ++i) {
    const int dx1 = cells[i].x - cells[i - 1].x, dy1 = cells[i].y - cells[i - 1].y;
    const int dx2 = cells[i + 1].x - cells[i].x, dy2 = cells[i + 1].y - cells[i].y;
    if (dx1 * dy2 != dy1 * dx2) {
      out.push_back(cells[i]);
    }
  }
  out.push_back(cells.back());
  return out;
}

void AStarPlanner::set_params(const SearchParams& params) {
  const bool unknown_changed = params.unknown_is_obstacle != params_.unknown_is_obstacle;
  params_ = params;
  if (has_map()) {
    if (unknown_changed) {
      distances_.build(geometry_, params_.unknown_is_obstacle);
    }
    rebuild_search_grid();
  }
}

void AStarPlanner::set_map(const OccupancyGrid& grid) {
  geometry_ = grid;
  if (grid.empty()) {
    return;
  }
  distances_.build(grid, params_.unknown_is_obstacle);
  rebuild_search_grid();
}

void AStarPlanner::rebuild_search_grid() {
  const auto& d = distances_.distances();
  valid_.resize(d.size());
  cost_.resize(d.size());
  const double dmin = params_.min_distance_to_obstacle;
  const double dmax = params_.max_distance_with_cost;
  const double alpha = params_.distance_cost_exponent;
  for (size_t i = 0; i < d.size(); ++i) {
    valid_[i] = d[i] > dmin ? 1 : 0;
    cost_[i] = (valid_[i] && d[i] < dmax) ? std::pow(dmax - d[i], alpha) : 0.0;
  }
  search_.set_grid(geometry_.width(), geometry_.height(), valid_, &cost_);
}

bool AStarPlanner::is_valid_cell(int x, int y) const {
  return has_map() && geometry_.in_bounds(x, y) && valid_[geometry_.index(x, y)] != 0;
}

bool AStarPlanner::is_path_valid(const std::vector<Pose2D>& path) const {
  if (!has_map() || path.empty()) {
    return false;
  }
  bool reached_valid = false;  // tolerate invalid cells only at the very start (the robot's own cell)
  const double step = 0.25 * geometry_.meters_per_cell();
  for (size_t i = 0; i + 1 < path.size() || (i == 0 && path.size() == 1); ++i) {
    const Pose2D& a = path[i];
    const Pose2D& b = path.size() == 1 ? path[0] : path[i + 1];
    const double len = distance(a, b);
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const Cell c = geometry_.world_to_cell(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y));
      const bool valid = is_valid_cell(c.x, c.y);
      if (valid) {
        reached_valid = true;
      } else if (reached_valid || i > 0) {
        return false;
      }
    }
    if (path.size() == 1) {
      break;
    }
  }
  return reached_valid;
}

std::optional<Cell> AStarPlanner::escape_cell(Cell start) const {
  // Breadth-first over cells that are not obstacles, within the radius; the valid cell nearest
  // (Euclidean) to the start wins.
  const double mpc = geometry_.meters_per_cell();
  const int r = static_cast<int>(std::ceil(params_.start_escape_radius / mpc));
  const int side = 2 * r + 1;
  std::vector<uint8_t> seen(static_cast<size_t>(side) * static_cast<size_t>(side), 0);
  std::vector<Cell> queue{start};
  seen[static_cast<size_t>(r) * side + r] = 1;
  std::optional<Cell> best;
  double best_d2 = 0.0;
  for (size_t q = 0; q < queue.size(); ++q) {
    const Cell c = queue[q];
    if (is_valid_cell(c.x, c.y)) {
      const double d2 = std::pow(c.x - start.x, 2) + std::pow(c.y - start.y, 2);
      if (!best || d2 < best_d2) {
        best = c;
        best_d2 = d2;
      }
      continue;  // do not search beyond valid cells
    }
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        const int lx = n.x - start.x + r, ly = n.y - start.y + r;
        if (lx < 0 || ly < 0 || lx >= side || ly >= side || !geometry_.in_bounds(n)) {
          continue;
        }
        if ((n.x - start.x) * (n.x - start.x) + (n.y - start.y) * (n.y - start.y) > r * r) {
          continue;
        }
        uint8_t& m = seen[static_cast<size_t>(ly) * side + lx];
        if (m || distances_.distance(n.x, n.y) <= 0.0) {
          continue;
        }
        m = 1;
        queue.push_back(n);
      }
    }
  }
  return best;
}

PlanResult AStarPlanner::fail(const Pose2D& start, PlanStatus status, std::string reason) const {
  PlanResult r;
  r.status = status;
  r.reason = std::move(reason);
  r.path = {start};
  return r;
}

PlanResult AStarPlanner::plan(const Pose2D& start, const Pose2D& goal) {
  const auto finite = [](const Pose2D& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
  };
  if (!finite(start) || !finite(goal)) {
    return fail(start, PlanStatus::kInvalidInput,
                fmt::format("non-finite pose: start ({}, {}, {}), goal ({}, {}, {})", start.x, start.y, start.theta,
                            goal.x, goal.y, goal.theta));
  }
  if (!has_map()) {
    return fail(start, PlanStatus::kInvalidInput, "no map");
  }
  if (!(params_.min_distance_to_obstacle >= 0.0) || !(params_.max_distance_with_cost >= 0.0) ||
      !std::isfinite(params_.distance_cost_exponent) || params_.distance_cost_exponent < 0.0) {
    return fail(start, PlanStatus::kInvalidInput, "invalid planning parameters");
  }
  const Cell s = geometry_.world_to_cell(start.x, start.y);
  const Cell g = geometry_.world_to_cell(goal.x, goal.y);
  if (!geometry_.in_bounds(s)) {
    return fail(start, PlanStatus::kStartOutsideMap, fmt::format("start ({:.3f}, {:.3f}) is outside the map", start.x, start.y));
  }
  if (!geometry_.in_bounds(g)) {
    return fail(start, PlanStatus::kGoalOutsideMap, fmt::format("goal ({:.3f}, {:.3f}) is outside the map", goal.x, goal.y));
  }
  std::optional<Cell> escape;
  if (!is_valid_cell(s.x, s.y) && params_.start_escape_radius > 0.0 && distances_.distance(s.x, s.y) > 0.0) {
    escape = escape_cell(s);
  }
  if (!is_valid_cell(s.x, s.y) && !escape) {
    return fail(start, PlanStatus::kStartInObstacle,
                fmt::format("start ({:.3f}, {:.3f}) is {:.3f} m from an obstacle (needs more than {:.3f} m)", start.x,
                            start.y, distances_.distance(s.x, s.y), params_.min_distance_to_obstacle));
  }
  if (!is_valid_cell(g.x, g.y)) {
    return fail(start, PlanStatus::kGoalInObstacle,
                fmt::format("goal ({:.3f}, {:.3f}) is {:.3f} m from an obstacle (needs more than {:.3f} m)", goal.x,
                            goal.y, distances_.distance(g.x, g.y), params_.min_distance_to_obstacle));
  }
  const Cell from = escape ? *escape : s;
  GridSearchResult found = search_.search(from.x, from.y, g.x, g.y, Heuristic::kEuclidean);
  if (!found.found) {
    PlanResult r = fail(start, PlanStatus::kNoPath,
                        fmt::format("no path from ({:.3f}, {:.3f}) to ({:.3f}, {:.3f}) after {} expansions", start.x,
                                    start.y, goal.x, goal.y, found.expansions));
    r.expansions = found.expansions;
    return r;
  }
  std::vector<Cell> cells;
  cells.reserve(found.cells.size());
  const int w = geometry_.width();
  for (int idx : found.cells) {
    cells.push_back(Cell{idx % w, idx / w});
  }
  const std::vector<Cell> pruned = prune_collinear(cells);
  PlanResult r;
  r.status = PlanStatus::kOk;
  r.cost = found.cost;
  r.expansions = found.expansions;
  r.num_cells = static_cast<int>(cells.size());
  r.path.push_back(start);
  for (size_t i = escape ? 0 : 1; i + 1 < pruned.size(); ++i) {
    const Point2 c = geometry_.cell_center(pruned[i].x, pruned[i].y);
    const Pose2D& prev = r.path.back();
    r.path.push_back(Pose2D{c.x, c.y, std::atan2(c.y - prev.y, c.x - prev.x)});
  }
  if (pruned.size() > 1 || escape || distance(start, goal) > 0.0) {
    r.path.push_back(goal);
  }
  return r;
}

}  // namespace botlab::planning
