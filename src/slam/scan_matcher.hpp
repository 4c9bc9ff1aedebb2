#pragma once
// Correlative scan matcher (Olson 2009, "Real-time correlative scan matching"), I/O-free.
//
// The map is an ObstacleDistanceField (squared cell distance to the nearest obstacle, as the
// sensor model uses it). For each match a local likelihood grid is built around the initial pose,
//   L(c) = exp(-d(c)^2 / (2 sigma^2))     (0 where no obstacle lies within the field's radius),
// plus `levels` max-pooled copies: level h holds at cell c the maximum of L over the 2^h x 2^h
// block whose lower-left cell is c, so the score of a translation block at level h bounds every
// translation inside it from above. The search:
//   1. for every heading of the window (step chosen so that the farthest point moves about a cell),
//      the points are rotated once and discretised to cells;
//   2. branch-and-bound over translations: candidates at the coarsest level cover 2^H x 2^H cell
//      offsets, are sorted by bound and split into four children down to level 0, where the score
//      is exact; a branch whose bound is not above the best score so far is cut. The result is the
//      best discretised pose of the whole window (exhaustive, not greedy);
//   3. local refinement: Gauss-Newton (Levenberg-Marquardt damped) on sum (1 - B(T p_i))^2 with B
//      the bilinear interpolation of L, kept only if it raises the score.
//   4. the prior: poses within sigma and 2 deg of the initial pose are its basin. The best of the
//      basin (the initial pose, its own refinement, the search's result if it lies there) stands
//      unless the search's result lies outside and scores `jump_margin` higher (a jump). A corridor, or a map still growing
//      ahead of the robot, has many poses that score almost alike along the axis, and the best of
//      them by a hair is far from the truth; a jump needs evidence (a collision, a wheel slip).
// The score is the mean of L over the points (0..1). The information matrix J^T J of the
// refinement at the solution tells how well the match is constrained: in a featureless corridor
// the direction along the axis carries almost no information, the ratio of the smallest to the
// largest eigenvalue of its position block drops, and the result is flagged `degenerate` (its
// weak direction is reported so that a caller can keep only the constrained part).
#include <cstdint>
#include <vector>

#include "common/pose2d.hpp"
#include "common/occupancy_grid.hpp"
#include "slam/obstacle_distance.hpp"

namespace botlab::slam {

struct ScanMatcherConfig {
  double window_xy = 0.3;       // m, search half-width in x and y around the initial pose
  double window_theta = 0.35;   // rad, search half-width in heading
  double angle_step = 0.0;      // rad; 0 = from the farthest point (it moves about one cell)
  int levels = 4;               // max-pooled levels above the fine grid (2^levels cells coarsest)
  double sigma = 0.05;          // m, width of the likelihood around obstacles
  double min_score = 0.3;       // a match below this mean likelihood is not good
  int refine_iterations = 10;   // Gauss-Newton steps (0 = no refinement)
  double min_information_ratio = 0.02;  // smallest/largest eigenvalue of the xy information: below = degenerate
  double jump_margin = 0.05;    // the search's best replaces the local optimum only when it scores this much higher
};

struct ScanMatchResult {
  bool found = false;       // some pose of the window scored at least min_score
  bool degenerate = false;  // position poorly constrained in one direction (see weak_x, weak_y)
  Pose2D pose;              // best pose (world)
  double score = 0.0;       // mean likelihood at `pose` (bilinear)
  double initial_score = 0.0;  // mean likelihood at the initial pose (bilinear)
  double information_ratio = 0.0;  // smallest / largest eigenvalue of the xy information
  double weak_x = 0.0, weak_y = 0.0;  // unit vector of the least constrained direction
  double information[9] = {};   // J^T J / N at the solution (x, y, theta; rows)
  int64_t evaluated = 0;    // candidate scores computed (all levels), for benchmarks
  bool good() const { return found && !degenerate; }
};

class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatcherConfig& config);

  /// The map: a distance field whose cell (0, 0) has its lower-left corner at (origin_x, origin_y).
  /// The field is referenced, not copied: it must outlive the matches.
  void set_field(const ObstacleDistanceField* field, double origin_x, double origin_y, double meters_per_cell);

  /// Matches points (m, robot frame) against the map around `initial` (robot pose, world).
  ScanMatchResult match(const std::vector<Point2>& points, const Pose2D& initial);
  /// Gauss-Newton refinement of `pose` on the last match's local grid (no search); returns the
  /// refined pose, or `pose` itself when that scores better.
  Pose2D refine_pose(const std::vector<Point2>& points, const Pose2D& pose) const;
  /// Mean bilinear likelihood of the points at `pose` over the last match's local grid.
  double score(const std::vector<Point2>& points, const Pose2D& pose) const;

  const ScanMatcherConfig& config() const { return config_; }

 private:
  struct Candidate {
    float score;
    int angle, dx, dy;
  };
  void build_local(const std::vector<Point2>& points, const Pose2D& initial);
  float level_value(int level, int x, int y) const;
  double bilinear(double u, double v, double* du, double* dv) const;
  void refine(const std::vector<Point2>& points, Pose2D& pose, ScanMatchResult& out) const;
  float block_score(int level, const std::vector<int>& cx, const std::vector<int>& cy, int dx, int dy) const;

  ScanMatcherConfig config_;
  const ObstacleDistanceField* field_ = nullptr;
  double origin_x_ = 0.0, origin_y_ = 0.0, res_ = 0.05;
  std::vector<float> lut_;  // likelihood by field code
  // Local grids: level 0 = fine likelihood; cell (0, 0) = field cell (lx0_, ly0_).
  int lx0_ = 0, ly0_ = 0, lw_ = 0, lh_ = 0;
  std::vector<std::vector<float>> grids_;
  std::vector<Candidate> scratch_;
};

}  // namespace botlab::slam
