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

void GridSearch::heap_push(const HeapEntry& e) {
  // Sift up. Ties in f go to the smaller h (deeper node), which saves expansions on open ground.
  heap_.push_back(e);
  size_t i = heap_.size() - 1;
  while (i > 0) {
    const size_t parent = (i - 1) / 2;
    const HeapEntry& p = heap_[parent];
    if (p.f < e.f || (p.f == e.f && p.h <= e.h)) {
      break;
    }
    heap_[i] = p;
    i = parent;
  }
  heap_[i] = e;
}

GridSearch::HeapEntry GridSearch::heap_pop() {
  const HeapEntry top = heap_[0];
  const HeapEntry last = heap_.back();
  heap_.pop_back();
  const size_t n = heap_.size();
  if (n == 0) {
    return top;
  }
  size_t i = 0;
  while (true) {
    size_t child = 2 * i + 1;
    if (child >= n) {
      break;
    }
    if (child + 1 < n) {
      const HeapEntry& a = heap_[child];
      const HeapEntry& b = heap_[child + 1];
      if (b.f < a.f || (b.f == a.f && b.h < a.h)) {
        ++child;
      }
    }
    const HeapEntry& c = heap_[child];
    if (last.f < c.f || (last.f == c.f && last.h <= c.h)) {
      break;
    }
    heap_[i] = c;
    i = child;
  }
  heap_[i] = last;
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
  const auto h_of = [&](uint32_t idx) -> double {
    const int x = static_cast<int>(idx % static_cast<uint32_t>(pw));
    const int y = static_cast<int>(idx / static_cast<uint32_t>(pw));
    const double dx = std::abs(x - (goal_x + 1));
    const double dy = std::abs(y - (goal_y + 1));
    if (heuristic == Heuristic::kOctile) {
      return dx > dy ? dx + (kSqrt2 - 1.0) * dy : dy + (kSqrt2 - 1.0) * dx;
    }
    return std::sqrt(dx * dx + dy * dy);
  };
  // Neighbour offsets: cardinals E, W, N, S, then diagonals NE, NW, SE, SW.
  const int32_t off[8] = {1, -1, pw, -pw, pw + 1, pw - 1, -pw + 1, -pw - 1};

  heap_.clear();
  nodes_[start] = Node{0.0, start, open_gen};
  const double h0 = h_of(start);
  heap_push(HeapEntry{h0, static_cast<float>(h0), start});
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
      const double h = h_of(nb);
      heap_push(HeapEntry{ng + h, static_cast<float>(h), nb});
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
