#include "slam/pose_graph.hpp"

#include <ceres/ceres.h>

#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace botlab::slam {
namespace {

template <class T>
T wrap(const T& a) {
  const T two_pi = T(2.0 * M_PI);
  return a - two_pi * ceres::floor((a + T(M_PI)) / two_pi);
}

// Residual of one edge: the measured pose of b in a's frame against the estimate, whitened.
struct RelativePoseError {
  RelativePoseError(const Pose2D& m, double sigma_xy, double sigma_theta)
      : mx(m.x), my(m.y), mt(m.theta), wxy(1.0 / sigma_xy), wt(1.0 / sigma_theta) {}
  template <class T>
  bool operator()(const T* a, const T* b, T* r) const {
    const T c = ceres::cos(a[2]), s = ceres::sin(a[2]);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    r[0] = (c * dx + s * dy - T(mx)) * T(wxy);
    r[1] = (-s * dx + c * dy - T(my)) * T(wxy);
    r[2] = wrap(b[2] - a[2] - T(mt)) * T(wt);
    return true;
  }
  double mx, my, mt, wxy, wt;
};

}  // namespace

int PoseGraph::add_node(const Pose2D& pose) {
  nodes_.push_back(pose);
  return static_cast<int>(nodes_.size()) - 1;
}

void PoseGraph::add_edge(const PoseGraphEdge& edge) {
  const int n = static_cast<int>(nodes_.size());
  if (edge.from < 0 || edge.to < 0 || edge.from >= n || edge.to >= n || edge.from == edge.to) {
    throw std::out_of_range("pose graph edge between missing nodes");
  }
  if (!(edge.sigma_xy > 0.0) || !(edge.sigma_theta > 0.0) || !std::isfinite(edge.sigma_xy) ||
      !std::isfinite(edge.sigma_theta)) {
    throw std::invalid_argument("pose graph edge sigma must be positive and finite");
  }
  edges_.push_back(edge);
  loop_edges_ += edge.loop ? 1 : 0;
}

void PoseGraph::clear() {
  nodes_.clear();
  edges_.clear();
  loop_edges_ = 0;
}

PoseGraphSummary PoseGraph::optimize(const PoseGraphOptions& options) {
  PoseGraphSummary out;
  if (nodes_.size() < 2 || edges_.empty()) return out;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::array<double, 3>> x(nodes_.size());
  for (size_t i = 0; i < nodes_.size(); ++i) x[i] = {nodes_[i].x, nodes_[i].y, nodes_[i].theta};
  ceres::Problem problem;
  for (const PoseGraphEdge& e : edges_) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseError, 3, 3, 3>(
        new RelativePoseError(e.relative, e.sigma_xy, e.sigma_theta));
    ceres::LossFunction* loss = e.loop ? new ceres::HuberLoss(options.huber_scale) : nullptr;
    problem.AddResidualBlock(cost, loss, x[static_cast<size_t>(e.from)].data(), x[static_cast<size_t>(e.to)].data());
  }
  problem.SetParameterBlockConstant(x[0].data());
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.max_num_iterations = options.max_iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  out.usable = summary.IsSolutionUsable();
  out.iterations = static_cast<int>(summary.iterations.size());
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  std::vector<Pose2D> solved;
  solved.reserve(nodes_.size());
  for (const auto& v : x) {
    solved.push_back({v[0], v[1], wrap_angle(v[2])});
    const Pose2D& p = solved.back();
    out.usable = out.usable && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
  }
  if (out.usable) {
    for (size_t i = 0; i < nodes_.size(); ++i) {
      out.max_shift = std::max(out.max_shift, std::hypot(solved[i].x - nodes_[i].x, solved[i].y - nodes_[i].y));
    }
    nodes_ = std::move(solved);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace botlab::slam
