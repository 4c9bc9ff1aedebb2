#include "sim/maze.hpp"

#include <algorithm>
#include <deque>

#include "common/random.hpp"

namespace botlab::sim {

namespace {
constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};
}  // namespace

Point2 Maze::tile_center(int column, int row) const { return {column * tile_, row * tile_}; }

bool Maze::open(int column, int row, int direction) const {
  if (column < 0 || row < 0 || column >= columns_ || row >= rows_ || direction < 0 || direction > 3) return false;
  return (open_[index(column, row)] >> direction) & 1U;
}

Maze Maze::generate(const MazeParams& p) {
  if (p.columns < 1 || p.rows < 1) throw WorldError("maze needs at least 1 x 1 tiles");
  if (!(p.tile_size > 0.0)) throw WorldError("maze tile_size must be positive");
  if (p.columns * static_cast<int64_t>(p.rows) > 10000) throw WorldError("maze larger than 10000 tiles");
  Maze m;
  m.columns_ = p.columns;
  m.rows_ = p.rows;
  m.tile_ = p.tile_size;
  m.open_.assign(static_cast<size_t>(p.columns * p.rows), 0);
  Rng rng(static_cast<uint64_t>(p.seed));

  auto carve = [&m](int c, int r, int d) {
    m.open_[m.index(c, r)] |= static_cast<uint8_t>(1U << d);
    m.open_[m.index(c + kDx[d], r + kDy[d])] |= static_cast<uint8_t>(1U << ((d + 2) % 4));
  };
  auto inside = [&p](int c, int r) { return c >= 0 && r >= 0 && c < p.columns && r < p.rows; };

  // Random spanning tree by depth-first backtracking: every tile reachable.
  std::vector<uint8_t> visited(m.open_.size(), 0);
  std::vector<Cell> stack{{0, 0}};
  visited[0] = 1;
  while (!stack.empty()) {
    const Cell cur = stack.back();
    int options[4];
    int n = 0;
    for (int d = 0; d < 4; ++d) {
      const int nc = cur.x + kDx[d], nr = cur.y + kDy[d];
      if (inside(nc, nr) && !visited[m.index(nc, nr)]) options[n++] = d;
    }
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    const int d = options[rng.below(static_cast<uint64_t>(n))];
    carve(cur.x, cur.y, d);
    const Cell next{cur.x + kDx[d], cur.y + kDy[d]};
    visited[m.index(next.x, next.y)] = 1;
    stack.push_back(next);
  }
  // Extra openings: remove random interior walls (loops, as competition mazes have).
  for (int k = 0, tries = 0; k < p.extra_openings && tries < 1000; ++tries) {
    const int c = static_cast<int>(rng.below(static_cast<uint64_t>(p.columns)));
    const int r = static_cast<int>(rng.below(static_cast<uint64_t>(p.rows)));
    const int d = static_cast<int>(rng.below(2));  // +x or +y
    if (!inside(c + kDx[d], r + kDy[d]) || m.open(c, r, d)) continue;
    carve(c, r, d);
    ++k;
  }

  // Walls: between tiles where closed, plus the outer boundary. Tile (c, r) spans
  // [(c-0.5)t, (c+0.5)t] x [(r-0.5)t, (r+0.5)t].
  const double t = p.tile_size;
  std::vector<Segment> segs;
  auto corner = [t](int i, int j) { return Point2{(i - 0.5) * t, (j - 0.5) * t}; };
  // Which grid vertices (i, j) in [0, columns] x [0, rows] touch a wall.
  std::vector<uint8_t> vertex_used(static_cast<size_t>((p.columns + 1) * (p.rows + 1)), 0);
  auto use = [&](int i, int j) { vertex_used[static_cast<size_t>(j * (p.columns + 1) + i)] = 1; };
  for (int r = 0; r < p.rows; ++r) {
    for (int c = 0; c < p.columns; ++c) {
      // East side of tile (c, r): from vertex (c+1, r) to (c+1, r+1).
      if (!m.open(c, r, 0)) {
        segs.push_back({corner(c + 1, r), corner(c + 1, r + 1)});
        use(c + 1, r);
        use(c + 1, r + 1);
      }
      // North side: from (c, r+1) to (c+1, r+1).
      if (!m.open(c, r, 1)) {
        segs.push_back({corner(c, r + 1), corner(c + 1, r + 1)});
        use(c, r + 1);
        use(c + 1, r + 1);
      }
      if (c == 0) {
        segs.push_back({corner(0, r), corner(0, r + 1)});
        use(0, r);
        use(0, r + 1);
      }
      if (r == 0) {
        segs.push_back({corner(c, 0), corner(c + 1, 0)});
        use(c, 0);
        use(c + 1, 0);
      }
    }
  }
  // Free-standing posts at interior vertices that no wall touches.
  std::vector<Cell> free_vertices;
  for (int j = 1; j < p.rows; ++j) {
    for (int i = 1; i < p.columns; ++i) {
      if (!vertex_used[static_cast<size_t>(j * (p.columns + 1) + i)]) free_vertices.push_back({i, j});
    }
  }
  const double h = 0.5 * p.obstacle_size;
  for (int k = 0; k < p.obstacles && !free_vertices.empty() && p.obstacle_size > 0.0; ++k) {
    const size_t pick = static_cast<size_t>(rng.below(free_vertices.size()));
    const Point2 v = corner(free_vertices[pick].x, free_vertices[pick].y);
    free_vertices.erase(free_vertices.begin() + static_cast<std::ptrdiff_t>(pick));
    const Point2 q[4] = {{v.x - h, v.y - h}, {v.x + h, v.y - h}, {v.x + h, v.y + h}, {v.x - h, v.y + h}};
    for (int e = 0; e < 4; ++e) segs.push_back({q[e], q[(e + 1) % 4]});
    ++m.obstacles_placed_;
  }
  m.world_ = World::from_segments(std::move(segs));
  return m;
}

std::vector<Cell> Maze::shortest_path(Cell a, Cell b) const {
  auto inside = [this](Cell c) { return c.x >= 0 && c.y >= 0 && c.x < columns_ && c.y < rows_; };
  if (!inside(a) || !inside(b)) return {};
  std::vector<int> parent(open_.size(), -2);
  std::deque<Cell> queue{a};
  parent[static_cast<size_t>(index(a.x, a.y))] = -1;
  while (!queue.empty()) {
    const Cell cur = queue.front();
    queue.pop_front();
    if (cur == b) break;
    for (int d = 0; d < 4; ++d) {
      if (!open(cur.x, cur.y, d)) continue;
      const Cell n{cur.x + kDx[d], cur.y + kDy[d]};
      auto& pn = parent[static_cast<size_t>(index(n.x, n.y))];
      if (pn != -2) continue;
      pn = index(cur.x, cur.y);
      queue.push_back(n);
    }
  }
  if (parent[static_cast<size_t>(index(b.x, b.y))] == -2) return {};
  std::vector<Cell> path;
  for (int at = index(b.x, b.y); at != -1; at = parent[static_cast<size_t>(at)]) {
    path.push_back({at % columns_, at / columns_});
  }
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<Point2> Maze::circuit() const {
  const std::vector<Cell> stops = {{0, 0}, {columns_ - 1, 0}, {columns_ - 1, rows_ - 1}, {0, rows_ - 1}, {0, 0}};
  std::vector<Cell> tiles;
  for (size_t k = 0; k + 1 < stops.size(); ++k) {
    const std::vector<Cell> leg = shortest_path(stops[k], stops[k + 1]);
    for (const Cell& c : leg) {
      if (tiles.empty() || !(tiles.back() == c)) tiles.push_back(c);
    }
  }
  std::vector<Point2> out;
  for (const Cell& c : tiles) out.push_back(tile_center(c.x, c.y));
  if (out.empty()) out.push_back(tile_center(0, 0));
  return out;
}

}  // namespace botlab::sim
