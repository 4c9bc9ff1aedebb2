#pragma once
// A 2-D pose graph, I/O-free: nodes are robot poses in the world, edges measured poses of one node
// in the frame of another (consecutive scans, loop closures) with their standard deviations.
// optimize() solves the non-linear least squares problem with Ceres (sparse Cholesky), the first
// node held fixed; loop-closure edges get a Huber loss, so one wrong closure bends the graph by a
// bounded amount instead of tearing it.
#include <cstddef>
#include <vector>

#include "common/pose2d.hpp"

namespace botlab::slam {

struct PoseGraphEdge {
  int from = 0, to = 0;
  Pose2D relative;           // measured pose of `to` in the frame of `from`
  double sigma_xy = 0.02;    // m
  double sigma_theta = 0.01;  // rad
  bool loop = false;         // a loop closure: robust (Huber) loss
};

struct PoseGraphOptions {
  double huber_scale = 1.0;  // whitened residual (in sigmas) beyond which a loop edge counts linearly
  int max_iterations = 50;
};

struct PoseGraphSummary {
  bool usable = false;       // Ceres returned a usable solution
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;
  double seconds = 0.0;
  double max_shift = 0.0;    // m, the largest change of a node's position
};

class PoseGraph {
 public:
  /// Returns the new node's index.
  int add_node(const Pose2D& pose);
  /// Throws std::out_of_range for a node that does not exist, std::invalid_argument for a sigma
  /// that is not positive and finite.
  void add_edge(const PoseGraphEdge& edge);
  /// Optimises every node but the first; returns what it did. Nodes stay as they were when Ceres
  /// finds no usable solution.
  PoseGraphSummary optimize(const PoseGraphOptions& options);

  const std::vector<Pose2D>& nodes() const { return nodes_; }
  const std::vector<PoseGraphEdge>& edges() const { return edges_; }
  size_t loop_edges() const { return loop_edges_; }
  void clear();

 private:
  std::vector<Pose2D> nodes_;
  std::vector<PoseGraphEdge> edges_;
  size_t loop_edges_ = 0;
};

}  // namespace botlab::slam
