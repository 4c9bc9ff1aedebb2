#pragma once
// A seeded generator of competition-like arenas: a rectangle of square tiles with walls between
// some of them (a random spanning tree, so every tile is reachable, plus a few extra openings
// that make loops), an outer wall, and a few free-standing posts at wall-free tile corners. Tile
// (0, 0) is centred on the world origin, tiles grow along +x (columns) and +y (rows).
#include <cstdint>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "sim/world.hpp"

namespace botlab::sim {

struct MazeParams {
  int columns = 7;
  int rows = 5;
  double tile_size = 0.61;     // m (two-foot course tiles)
  int extra_openings = 8;      // walls removed beyond the spanning tree
  int obstacles = 4;           // free-standing square posts at wall-free interior tile corners
  double obstacle_size = 0.10; // m, side of a post
  int64_t seed = 1;

  template <class V>
  void visit(V& v) {
    v("columns", columns, "maze tiles along x");
    v("rows", rows, "maze tiles along y");
    v("tile_size", tile_size, "tile side (m)");
    v("extra_openings", extra_openings, "walls removed beyond the spanning tree (makes loops)");
    v("obstacles", obstacles, "free-standing posts at wall-free tile corners");
    v("obstacle_size", obstacle_size, "side of a post (m)");
    v("seed", seed, "maze random seed");
  }
};

class Maze {
 public:
  /// Throws WorldError on sizes < 1 or a non-positive tile size.
  static Maze generate(const MazeParams& params);

  int columns() const { return columns_; }
  int rows() const { return rows_; }
  double tile_size() const { return tile_; }
  const World& world() const { return world_; }
  Point2 tile_center(int column, int row) const;
  /// True if the robot can pass between tile (c, r) and its neighbour in direction d
  /// (0 = +x, 1 = +y, 2 = -x, 3 = -y).
  bool open(int column, int row, int direction) const;
  /// Shortest tile sequence from a to b (breadth-first, inclusive); empty if unreachable.
  std::vector<Cell> shortest_path(Cell a, Cell b) const;
  /// A closed circuit of tile centres: from tile (0,0) through the far corners and back, the
  /// consecutive duplicate tiles removed. First point = last point = tile (0,0).
  std::vector<Point2> circuit() const;
  /// Number of free-standing posts actually placed.
  int obstacles_placed() const { return obstacles_placed_; }

 private:
  int index(int c, int r) const { return r * columns_ + c; }
  int columns_ = 0, rows_ = 0;
  double tile_ = 0.0;
  std::vector<uint8_t> open_;  // per tile, bit d set: open towards direction d
  World world_;
  int obstacles_placed_ = 0;
};

}  // namespace botlab::sim
