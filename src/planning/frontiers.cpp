#include "planning/frontiers.hpp"

#include <cmath>
#include <deque>
#include <limits>

#include "planning/astar.hpp"

namespace botlab::planning {

namespace {

std::optional<Cell> nearest_matching(const OccupancyGrid& map, Cell c, int radius, auto&& pred) {
  std::optional<Cell> best;
  int best_d2 = std::numeric_limits<int>::max();
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const Cell n{c.x + dx, c.y + dy};
      const int d2 = dx * dx + dy * dy;
      if (d2 < best_d2 && d2 <= radius * radius && map.in_bounds(n) && pred(n)) {
        best = n;
        best_d2 = d2;
      }
    }
  }
  return best;
}

}  // namespace

std::vector<Frontier> find_frontiers(const OccupancyGrid& map, const AStarPlanner& planner, const Pose2D& robot,
                                     const FrontierParams& params) {
  std::vector<Frontier> out;
  if (map.empty() || !std::isfinite(robot.x) || !std::isfinite(robot.y)) {
    return out;
  }
  const int w = map.width(), h = map.height();
  const auto& cells = map.cells();
  const auto is_free = [&](Cell c) { return cells[map.index(c.x, c.y)] < 0; };
  const int search_radius = std::max(1, static_cast<int>(std::ceil(0.3 / map.meters_per_cell())));
  const std::optional<Cell> seed = nearest_matching(map, map.world_to_cell(robot.x, robot.y), search_radius, is_free);
  if (!seed) {
    return out;
  }
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  // 1: reached free cell, 2: frontier cell, 3: frontier cell already clustered.
  std::vector<uint8_t> mark(n, 0);
  std::deque<Cell> queue;
  mark[map.index(seed->x, seed->y)] = 1;
  queue.push_back(*seed);
  const int d4[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  const int d8[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  std::vector<Cell> frontier_cells;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (const auto& d : d4) {
      const Cell nb{c.x + d[0], c.y + d[1]};
      if (!map.in_bounds(nb)) {
        continue;
      }
      uint8_t& m = mark[map.index(nb.x, nb.y)];
      if (m != 0) {
        continue;
      }
      const int8_t v = cells[map.index(nb.x, nb.y)];
      if (v < 0) {
        m = 1;
        queue.push_back(nb);
      } else if (v == 0) {
        m = 2;
        frontier_cells.push_back(nb);
      }
    }
  }
  // Cells the planner can reach from the robot: flood over valid cells without corner cutting.
  std::vector<uint8_t> reach(n, 0);
  std::vector<Cell> reachable;
  const Cell robot_cell = map.world_to_cell(robot.x, robot.y);
  const std::optional<Cell> start =
      nearest_matching(map, robot_cell, search_radius, [&](Cell c) { return planner.is_valid_cell(c.x, c.y); });
  if (start) {
    reach[map.index(start->x, start->y)] = 1;
    queue.push_back(*start);
    reachable.push_back(*start);
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      for (const auto& d : d8) {
        const Cell nb{c.x + d[0], c.y + d[1]};
        if (!planner.is_valid_cell(nb.x, nb.y) || reach[map.index(nb.x, nb.y)]) {
          continue;
        }
        if (d[0] != 0 && d[1] != 0 &&
            (!planner.is_valid_cell(c.x + d[0], c.y) || !planner.is_valid_cell(c.x, c.y + d[1]))) {
          continue;
        }
        reach[map.index(nb.x, nb.y)] = 1;
        queue.push_back(nb);
        reachable.push_back(nb);
      }
    }
  }
  // Cluster the frontier cells (8-connected).
  for (const Cell& f0 : frontier_cells) {
    if (mark[map.index(f0.x, f0.y)] != 2) {
      continue;
    }
    Frontier fr;
    mark[map.index(f0.x, f0.y)] = 3;
    queue.push_back(f0);
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      fr.cells.push_back(c);
      for (const auto& d : d8) {
        const Cell nb{c.x + d[0], c.y + d[1]};
        if (map.in_bounds(nb) && mark[map.index(nb.x, nb.y)] == 2) {
          mark[map.index(nb.x, nb.y)] = 3;
          queue.push_back(nb);
        }
      }
    }
    if (static_cast<int>(fr.cells.size()) < params.min_cells) {
      continue;
    }
    double sx = 0.0, sy = 0.0;
    for (const Cell& c : fr.cells) {
      const Point2 p = map.cell_center(c.x, c.y);
      sx += p.x;
      sy += p.y;
    }
    fr.centroid = {sx / static_cast<double>(fr.cells.size()), sy / static_cast<double>(fr.cells.size())};
    double best = std::numeric_limits<double>::infinity();
    for (const Cell& c : reachable) {
      const Point2 p = map.cell_center(c.x, c.y);
      const double d2 = (p.x - fr.centroid.x) * (p.x - fr.centroid.x) + (p.y - fr.centroid.y) * (p.y - fr.centroid.y);
      if (d2 < best) {
        best = d2;
        fr.target_cell = c;
        fr.target = p;
      }
    }
    if (fr.target_cell) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Cell& c : fr.cells) {
        const Point2 p = map.cell_center(c.x, c.y);
        nearest = std::min(nearest, std::hypot(p.x - fr.target.x, p.y - fr.target.y));
      }
      fr.target_to_frontier = nearest;
    }
    out.push_back(std::move(fr));
  }
  return out;
}

}  // namespace botlab::planning
