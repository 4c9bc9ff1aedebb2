#pragma once
// The A* core shared by the botlab planner and the Moving AI benchmark mode: an 8-connected grid
// (cardinal moves cost 1, diagonal sqrt(2)), no corner cutting (a diagonal move needs both side
// cells traversable), an optional extra cost for entering each cell, and an admissible,
// consistent heuristic (Euclidean or octile). Built for speed: the grid is stored with a
// one-cell blocked border so neighbours need no bounds checks, per-cell search state lives in flat
// arrays reset by a generation counter instead of clearing, and the open list is a 4-ary heap (a d-ary binary-heap variant) in
// a reused vector (lazy deletion). No allocation per node.
#include <cstdint>
#include <vector>

namespace botlab::planning {

enum class Heuristic { kEuclidean, kOctile };

struct GridSearchResult {
  bool found = false;
  double cost = 0.0;             // g of the goal (cells + extra costs)
  int64_t expansions = 0;        // nodes taken off the open list and expanded
  std::vector<int> cells;        // path as cell indices y*width + x, start first (empty if not found)
};

class GridSearch {
 public:
  /// Sets the grid: traversable[y*width + x] != 0 marks a cell that may be entered. cell_cost, if
  /// given (width*height values >= 0), is added when a cell is entered. Resets search state.
  void set_grid(int width, int height, const std::vector<uint8_t>& traversable,
                const std::vector<double>* cell_cost = nullptr);
  /// Search from start to goal cell (x, y). Start and goal must be in bounds; a start or goal that
  /// is not traversable gives "not found".
  GridSearchResult search(int start_x, int start_y, int goal_x, int goal_y, Heuristic heuristic);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Node {
    double g;
    uint32_t parent;  // padded index
    uint32_t gen;     // 2*search_id: open, 2*search_id+1: closed; anything else: unseen
  };
  struct HeapEntry {
    uint64_t key;  // f then h, see heap_key()
    uint32_t idx;
  };

  uint32_t padded(int x, int y) const { return static_cast<uint32_t>((y + 1) * pw_ + (x + 1)); }
  void heap_push(const HeapEntry& e);
  HeapEntry heap_pop();

  int width_ = 0, height_ = 0, pw_ = 0, ph_ = 0;
  std::vector<uint8_t> pass_;       // padded
  std::vector<double> extra_;       // padded, empty when no extra cost
  std::vector<Node> nodes_;         // padded
  std::vector<HeapEntry> heap_;
  uint32_t search_id_ = 0;
};

}  // namespace botlab::planning
