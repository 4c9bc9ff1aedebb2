#include "planning/jump_point_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace botlab::planning {

namespace {
constexpr uint32_t kNone = 0;  // index 0 is a border cell: never a jump point
constexpr double kSqrt2 = 1.4142135623730951;

double octile(int dx, int dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  const int lo = std::min(dx, dy), hi = std::max(dx, dy);
  return static_cast<double>(hi - lo) + kSqrt2 * static_cast<double>(lo);
}

// Min-heap on f; among equal f, the larger g first (the node nearer the goal).
bool heap_after(const auto& a, const auto& b) { return a.f > b.f || (a.f == b.f && a.g < b.g); }
}  // namespace

void JumpPointSearch::set_grid(int width, int height, const std::vector<uint8_t>& passable) {
  width_ = width;
  height_ = height;
  pw_ = width + 2;
  pass_.assign(static_cast<size_t>(pw_) * static_cast<size_t>(height + 2), 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      pass_[padded(x, y)] = passable[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)] ? 1 : 0;
    }
  }
  nodes_.assign(pass_.size(), Node{0.0, 0, 0, 0});
  search_id_ = 0;
}

double JumpPointSearch::octile_to_goal(uint32_t i) const {
  const int x = static_cast<int>(i % static_cast<uint32_t>(pw_)) - 1, y = static_cast<int>(i / static_cast<uint32_t>(pw_)) - 1;
  return octile(x - goal_x_, y - goal_y_);
}

// Scans from n in direction `step` (+-1 or +-pw); `side` is the perpendicular offset (pw or 1).
uint32_t JumpPointSearch::jump_straight(uint32_t n, int32_t step, int32_t side) const {
  for (;;) {
    n = static_cast<uint32_t>(static_cast<int32_t>(n) + step);
    if (!pass(n)) return kNone;
    if (n == goal_) return n;
    const int32_t back = static_cast<int32_t>(n) - step;
    if ((pass(n + static_cast<uint32_t>(side)) && !pass(static_cast<uint32_t>(back + side))) ||
        (pass(n - static_cast<uint32_t>(side)) && !pass(static_cast<uint32_t>(back - side)))) {
      return n;
    }
  }
}

// sx = +-1, sy = +-pw.
uint32_t JumpPointSearch::jump_diagonal(uint32_t n, int32_t sx, int32_t sy) const {
  for (;;) {
    const int32_t i = static_cast<int32_t>(n);
    if (!pass(static_cast<uint32_t>(i + sx)) || !pass(static_cast<uint32_t>(i + sy)) ||
        !pass(static_cast<uint32_t>(i + sx + sy))) {
      return kNone;
    }
    n = static_cast<uint32_t>(i + sx + sy);
    if (n == goal_) return n;
    if (jump_straight(n, sx, pw_) != kNone || jump_straight(n, sy, 1) != kNone) return n;
  }
}

void JumpPointSearch::relax(uint32_t from, uint32_t to, int dx, int dy) {
  const int fx = static_cast<int>(from % static_cast<uint32_t>(pw_)), fy = static_cast<int>(from / static_cast<uint32_t>(pw_));
  const int tx = static_cast<int>(to % static_cast<uint32_t>(pw_)), ty = static_cast<int>(to / static_cast<uint32_t>(pw_));
  const double g = nodes_[from].g + octile(tx - fx, ty - fy);
  Node& t = nodes_[to];
  const uint32_t open = 2 * search_id_, closed = open + 1;
  if (t.gen == closed) return;
  if (t.gen == open && t.g <= g) return;
  t.g = g;
  t.gen = open;
  t.dx = static_cast<int8_t>(dx);
  t.dy = static_cast<int8_t>(dy);
  heap_.push_back({g + octile_to_goal(to), g, to});
  std::push_heap(heap_.begin(), heap_.end(), [](const HeapEntry& a, const HeapEntry& b) { return heap_after(a, b); });
}

JumpPointResult JumpPointSearch::search(int start_x, int start_y, int goal_x, int goal_y) {
  JumpPointResult r;
  const auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < width_ && y < height_; };
  if (!inside(start_x, start_y) || !inside(goal_x, goal_y)) return r;
  const uint32_t start = padded(start_x, start_y);
  goal_ = padded(goal_x, goal_y);
  goal_x_ = goal_x;
  goal_y_ = goal_y;
  if (!pass(start) || !pass(goal_)) return r;
  if (start == goal_) {
    r.found = true;
    return r;
  }
  if (++search_id_ >= (1u << 30)) {  // generation counter wrap: reset the state once
    for (Node& n : nodes_) n.gen = 0;
    search_id_ = 1;
  }
  expansions_ = 0;
  heap_.clear();
  const uint32_t open = 2 * search_id_, closed = open + 1;
  nodes_[start] = Node{0.0, open, 0, 0};
  heap_.push_back({octile_to_goal(start), 0.0, start});
  const auto after = [](const HeapEntry& a, const HeapEntry& b) { return heap_after(a, b); };
  const int32_t pw = pw_;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), after);
    const HeapEntry e = heap_.back();
    heap_.pop_back();
    Node& n = nodes_[e.idx];
    if (n.gen == closed || e.g > n.g) continue;  // stale entry
    n.gen = closed;
    ++expansions_;
    if (e.idx == goal_) {
      r.found = true;
      r.length = n.g;
      r.expansions = expansions_;
      return r;
    }
    const uint32_t i = e.idx;
    const int dx = n.dx, dy = n.dy;
    const auto go = [&](int mx, int my) {
      uint32_t j;
      if (mx != 0 && my != 0) {
        j = jump_diagonal(i, mx, my * pw);
      } else if (mx != 0) {
        j = jump_straight(i, mx, pw);
      } else {
        j = jump_straight(i, my * pw, 1);
      }
      if (j != kNone) relax(i, j, mx, my);
    };
    if (dx == 0 && dy == 0) {  // the start: every direction
      for (int my = -1; my <= 1; ++my) {
        for (int mx = -1; mx <= 1; ++mx) {
          if (mx != 0 || my != 0) go(mx, my);
        }
      }
    } else if (dx != 0 && dy != 0) {  // diagonal: its two straight parts and itself
      go(dx, 0);
      go(0, dy);
      go(dx, dy);
    } else if (dx != 0) {  // horizontal; forced: a side cell whose cell behind is blocked
      go(dx, 0);
      const int32_t ii = static_cast<int32_t>(i);
      for (const int s : {1, -1}) {
        if (pass(static_cast<uint32_t>(ii + s * pw)) && !pass(static_cast<uint32_t>(ii + s * pw - dx))) {
          go(0, s);
          go(dx, s);
        }
      }
    } else {  // vertical
      go(0, dy);
      const int32_t ii = static_cast<int32_t>(i);
      for (const int s : {1, -1}) {
        if (pass(static_cast<uint32_t>(ii + s)) && !pass(static_cast<uint32_t>(ii + s - dy * pw))) {
          go(s, 0);
          go(s, dy);
        }
      }
    }
  }
  r.expansions = expansions_;
  return r;
}

}  // namespace botlab::planning
