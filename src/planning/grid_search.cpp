#include "planning/grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace botlab::planning {

namespace {
constexpr double kSqrt2 = 1.41421356237309504880;
}

void GridSearch::set_grid(int width, int height, const std::vector<uint8_t>& traversable,
                          const std::vector<double>* cell_cost) {
  const size_t n = static_cast<size_t>(std::max(width, 0)) * static_cast<size_t>(std::max(height, 0));
  if (width <= 0 || height <= 0 || traversable.size() != n || (cell_cost && cell_cost->size() != n)) {
    throw std::invalid_argument("GridSearch::set_grid: sizes do not match");
  }
  if (static_cast<int64_t>(width + 2) * (height + 2) >= (int64_t{1} << 31)) {
    throw std::invalid_argument("GridSearch::set_grid: grid too large");
  }
  width_ = width;
  height_ = height;
  pw_ = width + 2;
  ph_ = height + 2;
  const size_t pn = static_cast<size_t>(pw_) * static_cast<size_t>(ph_);
  pass_.assign(pn, 0);
  if (cell_cost) {
    extra_.assign(pn, 0.0);
  } else {
    extra_.clear();
  }
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t src = static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
      const uint32_t dst = padded(x, y);
      pass_[dst] = traversable[src] ? 1 : 0;
      if (cell_cost) {
        extra_[dst] = (*cell_cost)[src];
      }
    }
  }
  if (nodes_.size() != pn) {
    nodes_.assign(pn, Node{0.0, 0, 0});
    search_id_ = 0;
  }
}

namespace {
// Heap order: smaller f first; ties go to the smaller h (the deeper node), which saves
// expansions on open ground.
// The heap key packs f = g + h in fixed point (2^-20 units) in the high 43 bits and h (2^-10
// units, saturated) in the low 21: one integer comparison orders by f, then by the smaller h (ties
// go deep, which saves expansions on open ground), and compiles to conditional moves. Paths of
// equal cost tie exactly whatever the rounding of their sums; the ordering error is below 1e-6.
inline uint64_t heap_key(double f, double h) {
  const uint64_t fq = static_cast<uint64_t>(f * 1048576.0 + 0.5);
  const double hq = h * 1024.0;
  const uint64_t hk = hq >= 2097151.0 ? 2097151u : static_cast<uint64_t>(hq);
  return (fq << 21) | hk;
}
}  // namespace

// The open list is a 4-ary heap: half the depth of a binary heap, and the four children of a
// node share a cache line or two, which matters once the open list outgrows the L1 cache.
void GridSearch::heap_push(const HeapEntry& e) {
  heap_.push_back(e);
  HeapEntry* h = heap_.data();
  size_t i = heap_.size() - 1;
  while (i > 0) {
    const size_t parent = (i - 1) / 4;
    if (h[parent].key <= e.key) {
      break;
    }
    h[i] = h[parent];
    i = parent;
  }
  h[i] = e;
}

GridSearch::HeapEntry GridSearch::heap_pop() {
  HeapEntry* h = heap_.data();
  const HeapEntry top = h[0];
  const HeapEntry last = heap_.back();
  heap_.pop_back();
  const size_t n = heap_.size();
  if (n == 0) {
    return top;
  }
  size_t i = 0;
  while (true) {
    const size_t first = 4 * i + 1;
    if (first >= n) {
      break;
    }
    size_t best = first;
    const size_t end = std::min(first + 4, n);
    for (size_t c = first + 1; c < end; ++c) {
      best = h[c].key < h[best].key ? c : best;
    }
    if (last.key <= h[best].key) {
      break;
    }
    h[i] = h[best];
    i = best;
  }
  h[i] = last;
  return top;
}

GridSearchResult GridSearch::search(int start_x, int start_y, int goal_x, int goal_y, Heuristic heuristic) {
  GridSearchResult result;
  if (width_ <= 0 || start_x < 0 || start_y < 0 || start_x >= width_ || start_y >= height_ || goal_x < 0 ||
      goal_y < 0 || goal_x >= width_ || goal_y >= height_) {
    return result;
  }
  const uint32_t start = padded(start_x, start_y);
  const uint32_t goal = padded(goal_x, goal_y);
  if (!pass_[start] || !pass_[goal]) {
    return result;
  }
  // Generation counter: 2 values per search; wrap around by clearing once every 2^31 searches.
  if (search_id_ >= 0x7ffffffeu) {
    for (Node& node : nodes_) {
      node.gen = 0;
    }
    search_id_ = 0;
  }
  ++search_id_;
  const uint32_t open_gen = 2 * search_id_;
  const uint32_t closed_gen = open_gen + 1;

  const int pw = pw_;
  const int gx = goal_x + 1, gy = goal_y + 1;  // padded coordinates
  const auto h_of = [&](int x, int y) -> double {
    const double dx = std::abs(x - gx);
    const double dy = std::abs(y - gy);
    if (heuristic == Heuristic::kOctile) {
      return dx > dy ? dx + (kSqrt2 - 1.0) * dy : dy + (kSqrt2 - 1.0) * dx;
    }
    return std::sqrt(dx * dx + dy * dy);
  };
  // Neighbour offsets: cardinals E, W, N, S, then diagonals NE, NW, SE, SW.
  const int32_t off[8] = {1, -1, pw, -pw, pw + 1, pw - 1, -pw + 1, -pw - 1};
  const int off_x[8] = {1, -1, 0, 0, 1, -1, 1, -1};
  const int off_y[8] = {0, 0, 1, -1, 1, 1, -1, -1};

  heap_.clear();
  nodes_[start] = Node{0.0, start, open_gen};
  const double h0 = h_of(start_x + 1, start_y + 1);
  heap_push(HeapEntry{heap_key(h0, h0), start});
  const uint8_t* pass = pass_.data();
  const double* extra = extra_.empty() ? nullptr : extra_.data();
  Node* nodes = nodes_.data();

  while (!heap_.empty()) {
    const HeapEntry top = heap_pop();
    const uint32_t cur = top.idx;
    Node& cn = nodes[cur];
    if (cn.gen == closed_gen) {
      continue;  // stale duplicate
    }
    cn.gen = closed_gen;
    if (cur == goal) {
      result.found = true;
      result.cost = cn.g;
      break;
    }
    ++result.expansions;
    const double g = cn.g;
    const int cx = static_cast<int>(cur % static_cast<uint32_t>(pw));
    const int cy = static_cast<int>(cur / static_cast<uint32_t>(pw));
    const bool free_e = pass[cur + 1], free_w = pass[cur - 1];
    const bool free_n = pass[cur + pw], free_s = pass[cur - pw];
    const bool ok[8] = {free_e, free_w, free_n, free_s, free_n && free_e, free_n && free_w, free_s && free_e,
                        free_s && free_w};
    for (int d = 0; d < 8; ++d) {
      if (!ok[d]) {
        continue;
      }
      const uint32_t nb = static_cast<uint32_t>(static_cast<int32_t>(cur) + off[d]);
      if (!pass[nb]) {
        continue;
      }
      Node& nn = nodes[nb];
      if (nn.gen == closed_gen) {
        continue;
      }
      double ng = g + (d < 4 ? 1.0 : kSqrt2);
      if (extra) {
        ng += extra[nb];
      }
      if (nn.gen == open_gen && nn.g <= ng) {
        continue;
      }
      nn.g = ng;
      nn.parent = cur;
      nn.gen = open_gen;
      const double h = h_of(cx + off_x[d], cy + off_y[d]);
      heap_push(HeapEntry{heap_key(ng + h, h), nb});
    }
  }
  if (!result.found) {
    return result;
  }
  for (uint32_t c = goal;; c = nodes[c].parent) {
    const int x = static_cast<int>(c % static_cast<uint32_t>(pw)) - 1;
    const int y = static_cast<int>(c / static_cast<uint32_t>(pw)) - 1;
    result.cells.push_back(y * width_ + x);
    if (c == start) {
      break;
    }
  }
  std::reverse(result.cells.begin(), result.cells.end());
  return result;
}

}  // namespace botlab::planning
