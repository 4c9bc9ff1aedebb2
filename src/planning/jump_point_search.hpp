#pragma once
// Jump point search (Harabor & Grastien 2011, in the no-corner-cutting variant of their 2014
// paper) for uniform-cost grids under the Moving AI benchmark rules: 8-connected, cardinal moves
// cost 1, diagonal sqrt(2), a diagonal move needs both side cells passable. It returns the same
// optimal path length as A* with the octile heuristic while putting only jump points on the open
// list: straight runs are scanned without touching the heap, and a node is expanded only in the
// directions that cannot be reached as cheaply without it (natural and forced neighbours).
//
// Straight moves scan for a jump point: the goal, or a cell with a forced neighbour (a passable
// cell beside the run whose cell behind, towards the parent, is blocked). Diagonal moves have no
// forced neighbours in this variant; a diagonal run stops where a straight scan from it finds a
// jump point. The grid is stored with a blocked border, search state is reset by a generation
// counter, and nothing is allocated per query once the heap has grown.
#include <cstdint>
#include <vector>

namespace botlab::planning {

struct JumpPointResult {
  bool found = false;
  double length = 0.0;     // optimal path length in cells
  int64_t expansions = 0;  // jump points taken off the open list
};

class JumpPointSearch {
 public:
  /// passable[y*width + x] != 0 marks a passable cell.
  void set_grid(int width, int height, const std::vector<uint8_t>& passable);
  /// Start and goal outside the grid or blocked give "not found".
  JumpPointResult search(int start_x, int start_y, int goal_x, int goal_y);

 private:
  struct Node {
    double g;
    uint32_t gen;   // 2*search_id: open, 2*search_id+1: closed
    int8_t dx, dy;  // direction of the move that reached this node (0, 0 at the start)
  };
  struct HeapEntry {
    double f, g;
    uint32_t idx;
  };

  uint32_t padded(int x, int y) const { return static_cast<uint32_t>((y + 1) * pw_ + (x + 1)); }
  bool pass(uint32_t i) const { return pass_[i] != 0; }
  uint32_t jump_straight(uint32_t n, int32_t step, int32_t side) const;
  uint32_t jump_diagonal(uint32_t n, int32_t sx, int32_t sy) const;
  double octile_to_goal(uint32_t i) const;
  void relax(uint32_t from, uint32_t to, int dx, int dy);

  int width_ = 0, height_ = 0, pw_ = 0;
  std::vector<uint8_t> pass_;  // padded with a blocked border
  std::vector<Node> nodes_;
  std::vector<HeapEntry> heap_;
  uint32_t search_id_ = 0;
  uint32_t goal_ = 0;
  int goal_x_ = 0, goal_y_ = 0;
  int64_t expansions_ = 0;
};

}  // namespace botlab::planning
