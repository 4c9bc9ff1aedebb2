#pragma once
// The occupancy grid container shared by SLAM, planning and the simulator: int8 log-odds cells
// (positive leans occupied, negative free, 0 unknown), index y*width + x, plus world <-> cell
// conversion. The mapping algorithm itself lives in src/slam.
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace botlab {

struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

class OccupancyGrid {
 public:
  /// Largest grid accepted from files and messages (cells), to refuse absurd headers.
  static constexpr int64_t kMaxCells = int64_t{1} << 28;
  /// Plausible cell sizes (m) and extent: a finite but extreme header (a cell of 1e-300 m is 0
  /// as a float, an origin of 1e300 overflows every cell index) is refused.
  static constexpr double kMinCellSize = 1e-4;
  static constexpr double kMaxCellSize = 100.0;
  static constexpr double kMaxCoordinate = 1e6;  // |origin| and |origin + size| (m)

  OccupancyGrid() = default;
  /// Throws std::invalid_argument (see validate()).
  OccupancyGrid(int width, int height, double meters_per_cell, double origin_x, double origin_y,
                int8_t fill = 0);
  /// Throws std::invalid_argument on non-positive sizes, more than kMaxCells cells, a cell size
  /// outside [kMinCellSize, kMaxCellSize] (or NaN), or a grid reaching beyond kMaxCoordinate.
  static void validate(int width, int height, double meters_per_cell, double origin_x, double origin_y);

  int width() const { return width_; }
  int height() const { return height_; }
  double meters_per_cell() const { return meters_per_cell_; }
  double origin_x() const { return origin_x_; }
  double origin_y() const { return origin_y_; }
  bool empty() const { return cells_.empty(); }
  int64_t num_cells() const { return static_cast<int64_t>(cells_.size()); }

  bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool in_bounds(Cell c) const { return in_bounds(c.x, c.y); }

  int8_t operator()(int x, int y) const { return cells_[index(x, y)]; }
  int8_t& operator()(int x, int y) { return cells_[index(x, y)]; }
  int8_t at(Cell c) const { return cells_[index(c.x, c.y)]; }

  /// The cell containing a world point (floor of (p - origin) / meters_per_cell); may be out of bounds.
  Cell world_to_cell(double x, double y) const;
  /// The world coordinates of a cell's centre.
  Point2 cell_center(int x, int y) const;
  /// Continuous cell coordinates of a world point (cell (i, j) spans [i, i+1) x [j, j+1)).
  Point2 world_to_grid(double x, double y) const;

  size_t index(int x, int y) const { return static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x); }
  const std::vector<int8_t>& cells() const { return cells_; }
  std::vector<int8_t>& cells() { return cells_; }

  void fill(int8_t value);

  /// Enlarges the grid so that it holds the world box [min_x, max_x] x [min_y, max_y]: whole
  /// cells are added on the sides that need them (every cell keeps its value and world position;
  /// the origin moves by whole cells), one more than needed and at least `step_cells` on a side
  /// that grows, so a robot
  /// driving on does not copy the grid at every scan. The new cells hold `fill`. Returns false,
  /// leaving the grid unchanged, if the box is already inside, is not finite, or the grown grid
  /// would exceed `max_cells` cells or a valid grid (validate()).
  bool grow_to_include(double min_x, double min_y, double max_x, double max_y, int step_cells,
                       int64_t max_cells = kMaxCells, int8_t fill = 0);

 private:
  int width_ = 0;
  int height_ = 0;
  double meters_per_cell_ = 0.05;
  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
  std::vector<int8_t> cells_;
};

}  // namespace botlab
