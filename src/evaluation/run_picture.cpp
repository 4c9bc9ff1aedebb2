#include "evaluation/run_picture.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "common/grid_crop.hpp"
#include "common/grid_image.hpp"

namespace botlab::evaluation {

namespace {
std::vector<Point2> points(const std::vector<StampedPose>& poses) {
  std::vector<Point2> out;
  out.reserve(poses.size());
  for (const auto& p : poses) out.push_back({p.pose.x, p.pose.y});
  return out;
}
}  // namespace

void save_run_picture(const RunSummary& run, const RunEvaluation& evaluation, const std::string& png_path) {
  if (!run.final_map) throw std::invalid_argument("the run has no SLAM_MAP to draw");
  const OccupancyGrid shown = crop_to_observed(*run.final_map, 8);
  const int scale = std::clamp(900 / std::max(shown.width(), shown.height()), 1, 6);
  viz::GridImage img(shown, scale);
  img.draw_path(points(run.slam_path), viz::kOrange, 1);
  img.draw_path(points(run.true_path), viz::kBlue, 2);
  if (evaluation.home) img.draw_pose(*evaluation.home, viz::kGreen);
  if (evaluation.final_true_pose) img.draw_pose(*evaluation.final_true_pose, viz::kRed);
  img.save(png_path);
}

}  // namespace botlab::evaluation
