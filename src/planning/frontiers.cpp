#include "planning/frontiers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// A FIFO of cell indices that keeps what it has served: BFS order without a deque's allocations.
class IndexQueue {
 public:
  explicit IndexQueue(size_t reserve) { items_.reserve(reserve); }
  void push(int32_t i) { items_.push_back(i); }
  bool empty() const { return head_ == items_.size(); }
  int32_t pop() { return items_[head_++]; }
  void clear() {
    items_.clear();
    head_ = 0;
  }

 private:
  std::vector<int32_t> items_;
  size_t head_ = 0;
};

// The reachable cell nearest to `p` (squared distance between cell centres and p), ties going to
// the cell reached first by the flood (smallest order; `order` is on the grid padded to width pw). Searches square rings around p's cell
// outwards and stops once a ring cannot hold anything nearer: a cell on ring r is at least
// (r - 1) cells from p. Cost grows with the square of the distance to the answer, not with the
// number of reachable cells.
std::optional<Cell> nearest_reachable(const OccupancyGrid& map, const std::vector<int32_t>& order, int pw, Point2 p) {
  const int w = map.width(), h = map.height();
  const double mpc = map.meters_per_cell();
  const Cell c0 = map.world_to_cell(p.x, p.y);
  const int max_r = std::max({c0.x, w - 1 - c0.x, c0.y, h - 1 - c0.y});
  double best_d2 = std::numeric_limits<double>::infinity();
  int32_t best_order = std::numeric_limits<int32_t>::max();
  std::optional<Cell> best;
  const auto consider = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    const int32_t o = order[static_cast<size_t>((y + 1) * pw + (x + 1))];
    if (o < 0) return;
    const Point2 q = map.cell_center(x, y);
    const double d2 = (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y);
    if (d2 < best_d2 || (d2 == best_d2 && o < best_order)) {
      best_d2 = d2;
      best_order = o;
      best = Cell{x, y};
    }
  };
  for (int r = 0; r <= max_r; ++r) {
    if (best && r >= 1) {
      const double bound = static_cast<double>(r - 1) * mpc;
      if (bound * bound > best_d2) break;
    }
    if (r == 0) {
      consider(c0.x, c0.y);
      continue;
    }
    for (int x = c0.x - r; x <= c0.x + r; ++x) {
      consider(x, c0.y - r);
      consider(x, c0.y + r);
    }
    for (int y = c0.y - r + 1; y <= c0.y + r - 1; ++y) {
      consider(c0.x - r, y);
      consider(c0.x + r, y);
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
  // The floods run on grids padded by one blocked cell on every side, so neighbours are index
  // offsets with no bounds checks and no divisions.
  const int pw = w + 2;
  const size_t pn = static_cast<size_t>(pw) * static_cast<size_t>(h + 2);
  const auto pidx = [pw](int x, int y) { return static_cast<int32_t>((y + 1) * pw + (x + 1)); };
  const auto cell_of = [pw](int32_t i) { return Cell{i % pw - 1, i / pw - 1}; };
  constexpr uint8_t kBlocked = 4;  // padding
  // Per padded cell: 0 unvisited, 1 reached free cell, 2 frontier cell, 3 frontier cell already
  // clustered, kBlocked padding. `value` holds the map's log-odds (padding: occupied).
  std::vector<uint8_t> mark(pn, 0);
  std::vector<int8_t> value(pn, 100);
  for (int y = 0; y < h; ++y) {
    std::copy_n(cells.begin() + static_cast<std::ptrdiff_t>(map.index(0, y)), w,
                value.begin() + static_cast<std::ptrdiff_t>(pidx(0, y)));
  }
  for (int x = -1; x <= w; ++x) {
    mark[static_cast<size_t>(pidx(x, -1))] = kBlocked;
    mark[static_cast<size_t>(pidx(x, h))] = kBlocked;
  }
  for (int y = 0; y < h; ++y) {
    mark[static_cast<size_t>(pidx(-1, y))] = kBlocked;
    mark[static_cast<size_t>(pidx(w, y))] = kBlocked;
  }
  const int32_t d4[4] = {1, -1, pw, -pw};
  const int32_t d8[8] = {1, -1, pw, -pw, pw + 1, -pw + 1, pw - 1, -pw - 1};
  // The diagonal moves' two side cells, for the no-corner-cutting rule.
  const int32_t side_x[8] = {0, 0, 0, 0, 1, 1, -1, -1};
  const int32_t side_y[8] = {0, 0, 0, 0, pw, -pw, pw, -pw};
  IndexQueue queue(static_cast<size_t>(w) * static_cast<size_t>(h));
  mark[static_cast<size_t>(pidx(seed->x, seed->y))] = 1;
  queue.push(pidx(seed->x, seed->y));
  std::vector<int32_t> frontier_cells;
  while (!queue.empty()) {
    const int32_t i = queue.pop();
    for (const int32_t d : d4) {
      const size_t j = static_cast<size_t>(i + d);
      uint8_t& m = mark[j];
      if (m != 0) continue;
      const int8_t v = value[j];
      if (v < 0) {
        m = 1;
        queue.push(static_cast<int32_t>(j));
      } else if (v == 0) {
        m = 2;
        frontier_cells.push_back(static_cast<int32_t>(j));
      }
    }
  }
  // Cells the planner can reach from the robot: flood over valid cells without corner cutting.
  // order[i] is the position of padded cell i in the flood (-1: not reached or not valid).
  std::vector<uint8_t> valid(pn, 0);
  const std::vector<uint8_t>& planner_valid = planner.valid_cells();
  const bool same_grid = planner.has_map() && planner.map().width() == w && planner.map().height() == h &&
                         planner_valid.size() == static_cast<size_t>(w) * static_cast<size_t>(h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      valid[static_cast<size_t>(pidx(x, y))] =
          same_grid ? planner_valid[map.index(x, y)] : (planner.is_valid_cell(x, y) ? 1 : 0);
    }
  }
  std::vector<int32_t> order(pn, -1);
  int32_t reached = 0;
  const Cell robot_cell = map.world_to_cell(robot.x, robot.y);
  const std::optional<Cell> start = nearest_matching(
      map, robot_cell, search_radius, [&](Cell c) { return valid[static_cast<size_t>(pidx(c.x, c.y))] != 0; });
  if (start) {
    queue.clear();
    order[static_cast<size_t>(pidx(start->x, start->y))] = reached++;
    queue.push(pidx(start->x, start->y));
    while (!queue.empty()) {
      const int32_t i = queue.pop();
      for (int k = 0; k < 8; ++k) {
        const size_t j = static_cast<size_t>(i + d8[k]);
        if (!valid[j] || order[j] >= 0) continue;
        if (k >= 4 && (!valid[static_cast<size_t>(i + side_x[k])] || !valid[static_cast<size_t>(i + side_y[k])])) {
          continue;
        }
        order[j] = reached++;
        queue.push(static_cast<int32_t>(j));
      }
    }
  }
  // Cluster the frontier cells (8-connected).
  for (const int32_t f0 : frontier_cells) {
    if (mark[static_cast<size_t>(f0)] != 2) continue;
    Frontier fr;
    mark[static_cast<size_t>(f0)] = 3;
    queue.clear();
    queue.push(f0);
    while (!queue.empty()) {
      const int32_t i = queue.pop();
      fr.cells.push_back(cell_of(i));
      for (const int32_t d : d8) {
        uint8_t& m = mark[static_cast<size_t>(i + d)];
        if (m == 2) {
          m = 3;
          queue.push(i + d);
        }
      }
    }
    if (static_cast<int>(fr.cells.size()) < params.min_cells) continue;
    double sx = 0.0, sy = 0.0;
    for (const Cell& c : fr.cells) {
      const Point2 p = map.cell_center(c.x, c.y);
      sx += p.x;
      sy += p.y;
    }
    fr.centroid = {sx / static_cast<double>(fr.cells.size()), sy / static_cast<double>(fr.cells.size())};
    if (reached > 0) {
      fr.target_cell = nearest_reachable(map, order, pw, fr.centroid);
    }
    if (fr.target_cell) {
      fr.target = map.cell_center(fr.target_cell->x, fr.target_cell->y);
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
