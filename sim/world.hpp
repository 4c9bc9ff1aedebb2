#pragma once
// The simulated world: either an occupancy grid (cells > 0 are walls, e.g. a course .map) or a
// set of wall segments (a vector world). Answers the two questions the simulator asks: how far is
// the first wall along a ray, and how close is the nearest wall to a point.
//
// Vector world files (".world", plain text, one statement per line, '#' starts a comment):
//   wall x1 y1 x2 y2                   a wall segment, metres
//   box cx cy width height [yaw_deg]   a rectangle's four sides (an obstacle or a room)
//   polygon x1 y1 x2 y2 x3 y3 ...      a closed polygon (at least 3 vertices)
//   cone ... / block ...               objects for the camera (sim/scene_objects.hpp), skipped here
// Anything else (unknown keyword, missing or extra numbers, non-finite values, a zero-length
// wall) is a WorldError "file:line: problem".
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"

namespace botlab::sim {

class WorldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Segment {
  Point2 a;
  Point2 b;
};

struct Bounds {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
};

class World {
 public:
  /// A grid world: cells with value > occupied_above are walls (the cell squares are the walls).
  static World from_grid(OccupancyGrid grid, int occupied_above = 0);
  /// A vector world of zero-thickness wall segments. Throws WorldError if empty.
  static World from_segments(std::vector<Segment> segments);

  bool is_grid() const { return is_grid_; }
  /// Range to the first wall along the ray from (x, y) at `angle`, if one lies within max_range.
  /// Exact for both kinds (grid: cell boundaries by grid traversal; vector: segment intersection).
  std::optional<double> cast(double x, double y, double angle, double max_range) const;
  /// Distance from (x, y) to the nearest wall, or `cap` if none is closer.
  double clearance(double x, double y, double cap) const;
  /// Extent of the walls.
  Bounds bounds() const;

  const std::vector<Segment>& segments() const { return segments_; }
  const OccupancyGrid& grid() const { return grid_; }

  /// Ground-truth map: walls +127, everything else -127. A grid world keeps its own geometry; a
  /// vector world is rasterised at `meters_per_cell` over its bounds plus `margin`.
  OccupancyGrid ground_truth(double meters_per_cell = 0.05, double margin = 0.5) const;

 private:
  bool is_grid_ = false;
  OccupancyGrid grid_;
  int occupied_above_ = 0;
  std::vector<Segment> segments_;
};

/// Loads a world: ".map" files as grids (load_map_file), anything else as a vector world file.
/// Throws WorldError naming the file (and line) on any problem.
World load_world(const std::string& path);

/// A pose drawn uniformly from the free space the robot can reach from `from`: positions that keep
/// `clearance` from every wall and connect to `from` through such positions (on a 5 cm lattice, so
/// never inside a closed box), heading uniform. nullopt if `from` itself has no such room.
std::optional<Pose2D> random_free_pose(const World& world, double clearance, uint64_t seed, Point2 from);
World parse_world_text(const std::string& text, const std::string& source_name = "<world>");
/// One number of a .world line: a WorldError "<where>'tok' is not a number" (or "... is not
/// finite") otherwise. Shared by the walls and the scene objects (sim/scene_objects.hpp).
double parse_world_number(const std::string& tok, const std::string& where);
/// The vector-world text of a segment world (one `wall` line per segment).
std::string world_to_text(const World& world);

/// Writes `<stem>.map` and `<stem>.png` of world.ground_truth(). Throws on write errors.
void save_ground_truth(const World& world, const std::string& stem, double meters_per_cell = 0.05);

}  // namespace botlab::sim
