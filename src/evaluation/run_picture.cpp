#include "evaluation/run_picture.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "common/grid_crop.hpp"
#include "common/grid_image.hpp"

namespace botlab::evaluation {

namespace {
// The path as pieces: a step longer than `jump` (the simulator moving the robot, SLAM's estimate
// while it relocalizes) starts a new piece instead of drawing a line across the map.
std::vector<std::vector<Point2>> pieces(const std::vector<StampedPose>& poses, double jump = 0.2) {
  std::vector<std::vector<Point2>> out(1);
  for (size_t i = 0; i < poses.size(); ++i) {
    if (i > 0 && distance(poses[i - 1].pose, poses[i].pose) > jump) out.emplace_back();
    out.back().push_back({poses[i].pose.x, poses[i].pose.y});
  }
  return out;
}
}  // namespace

void save_run_picture(const RunSummary& run, const RunEvaluation& evaluation, const std::string& png_path) {
  if (!run.final_map) throw std::invalid_argument("the run has no SLAM_MAP to draw");
  const OccupancyGrid shown = crop_to_observed(*run.final_map, 8);
  const int scale = std::clamp(900 / std::max(shown.width(), shown.height()), 1, 6);
  viz::GridImage img(shown, scale);
  std::vector<StampedPose> slam;  // not while relocalizing (from the teleport to the drive home)
  for (const StampedPose& p : run.slam_path) {
    if (!run.relocalizing_at(p.utime)) slam.push_back(p);
  }
  for (const auto& piece : pieces(slam)) img.draw_path(piece, viz::kOrange, 1);
  for (const auto& piece : pieces(run.true_path)) img.draw_path(piece, viz::kBlue, 2);
  if (run.teleport_target) img.draw_pose(*run.teleport_target, viz::kRed);
  if (evaluation.home) img.draw_pose(*evaluation.home, viz::kGreen);
  if (evaluation.final_true_pose) img.draw_pose(*evaluation.final_true_pose, viz::kRed);
  img.save(png_path);
}

}  // namespace botlab::evaluation
