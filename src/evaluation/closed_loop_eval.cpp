#include "evaluation/closed_loop_eval.hpp"

#include <mbot_lcm_msgs/exploration_status_t.hpp>
#include <mbot_lcm_msgs/mbot_message_received_t.hpp>
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/path2D_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "common/channels.hpp"
#include "common/conversions.hpp"
#include "common/map_file.hpp"

namespace botlab::evaluation {

using mbot_lcm_msgs::exploration_status_t;

std::vector<uint8_t> reachable_free_space(const OccupancyGrid& truth, Point2 start) {
  if (truth.empty()) throw EvaluationError("the ground-truth map is empty");
  const Cell s = truth.world_to_cell(start.x, start.y);
  if (!truth.in_bounds(s)) {
    throw EvaluationError(fmt::format("start ({:.3f}, {:.3f}) is outside the ground-truth map", start.x, start.y));
  }
  if (truth.at(s) >= 0) {
    throw EvaluationError(fmt::format("start ({:.3f}, {:.3f}) is not in free space of the ground truth", start.x, start.y));
  }
  std::vector<uint8_t> mask(static_cast<size_t>(truth.num_cells()), 0);
  std::vector<Cell> stack{s};
  mask[truth.index(s.x, s.y)] = 1;
  constexpr int kDx[4] = {1, -1, 0, 0};
  constexpr int kDy[4] = {0, 0, 1, -1};
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    for (int k = 0; k < 4; ++k) {
      const int x = c.x + kDx[k], y = c.y + kDy[k];
      if (!truth.in_bounds(x, y) || truth(x, y) >= 0) continue;
      uint8_t& m = mask[truth.index(x, y)];
      if (m) continue;
      m = 1;
      stack.push_back({x, y});
    }
  }
  return mask;
}

Coverage compute_coverage(const OccupancyGrid& truth, Point2 start, const OccupancyGrid& slam_map) {
  const std::vector<uint8_t> mask = reachable_free_space(truth, start);
  Coverage c;
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) {
      if (!mask[truth.index(x, y)]) continue;
      ++c.reachable_cells;
      const Point2 p = truth.cell_center(x, y);
      const Cell m = slam_map.world_to_cell(p.x, p.y);
      if (!slam_map.in_bounds(m)) continue;
      const int8_t v = slam_map.at(m);
      if (v != 0) ++c.observed_cells;
      if (v < 0) ++c.explored_cells;
    }
  }
  c.reachable_area_m2 = static_cast<double>(c.reachable_cells) * truth.meters_per_cell() * truth.meters_per_cell();
  if (c.reachable_cells > 0) {
    c.explored_share = static_cast<double>(c.explored_cells) / static_cast<double>(c.reachable_cells);
    c.observed_share = static_cast<double>(c.observed_cells) / static_cast<double>(c.reachable_cells);
  }
  return c;
}

RunRecorder::RunRecorder(int path_stride) : stride_(std::max(1, path_stride)) {}

void RunRecorder::add(const LogEvent& ev) {
  RunSummary& s = summary_;
  ++s.events;
  ++s.channel_counts[ev.channel];
  if (s.first_event_us < 0) s.first_event_us = ev.timestamp;
  s.last_event_us = ev.timestamp;
  const std::string& ch = ev.channel;
  if (ch == channels::kTruePose) {
    const auto m = ev.decode<mbot_lcm_msgs::pose2D_t>();
    if (!m || !std::isfinite(m->x) || !std::isfinite(m->y) || !std::isfinite(m->theta)) {
      ++s.decode_failures;
      return;
    }
    if (!s.teleported()) s.true_before_teleport = stamped(*m);
    s.last_true = stamped(*m);
    if (s.completed_us >= 0 && !s.true_at_completed) s.true_at_completed = s.last_true;
    if (true_count_++ % stride_ == 0) s.true_path.push_back(*s.last_true);
  } else if (ch == channels::kSimTeleport) {
    const auto m = ev.decode<mbot_lcm_msgs::pose2D_t>();
    if (!m) {
      ++s.decode_failures;
      return;
    }
    if (!s.teleported()) {
      s.teleported_us = ev.timestamp;
      s.teleport_target = Pose2D{m->x, m->y, m->theta};
    }
  } else if (ch == channels::kSlamPose) {
    const auto m = ev.decode<mbot_lcm_msgs::pose2D_t>();
    if (!m || !std::isfinite(m->x) || !std::isfinite(m->y) || !std::isfinite(m->theta)) {
      ++s.decode_failures;
      return;
    }
    s.last_slam = stamped(*m);
    if (slam_count_++ % stride_ == 0) s.slam_path.push_back(*s.last_slam);
  } else if (ch == channels::kSlamMap) {
    const auto m = ev.decode<mbot_lcm_msgs::occupancy_grid_t>();
    if (!m) {
      ++s.decode_failures;
      return;
    }
    try {
      s.final_map = from_lcm(*m);
      ++s.slam_maps;
    } catch (const std::exception&) {
      ++s.decode_failures;
    }
  } else if (ch == channels::kExplorationStatus) {
    const auto m = ev.decode<exploration_status_t>();
    if (!m) {
      ++s.decode_failures;
      return;
    }
    s.last_state = m->state;
    auto first = [&](int64_t& at) {
      if (at < 0) at = ev.timestamp;
    };
    if (s.teleported()) {
      if (m->state == exploration_status_t::STATE_RETURNING_HOME) first(s.reloc_returning_us);
      if (m->state == exploration_status_t::STATE_COMPLETED_EXPLORATION) first(s.reloc_completed_us);
    }
    switch (m->state) {
      case exploration_status_t::STATE_EXPLORING_MAP: first(s.exploring_us); break;
      case exploration_status_t::STATE_RETURNING_HOME: first(s.returning_us); break;
      case exploration_status_t::STATE_COMPLETED_EXPLORATION: first(s.completed_us); break;
      case exploration_status_t::STATE_FAILED_EXPLORATION: first(s.failed_us); break;
      default: break;
    }
  } else if (ch == channels::kControllerPath) {
    if (ev.decode<mbot_lcm_msgs::path2D_t>()) {
      ++s.paths_sent;
    } else {
      ++s.decode_failures;
    }
  } else if (ch == channels::kMessageConfirm) {
    const auto m = ev.decode<mbot_lcm_msgs::mbot_message_received_t>();
    if (!m) {
      ++s.decode_failures;
    } else if (m->channel == channels::kControllerPath) {
      ++s.paths_confirmed;
    }
  }
}

RunSummary summarize_log(const std::string& path, bool* truncated, int path_stride) {
  LogReader reader(path);
  RunRecorder recorder(path_stride);
  while (auto ev = reader.next()) recorder.add(*ev);
  if (truncated) *truncated = reader.truncated();
  return recorder.summary();
}

RunEvaluation evaluate_run(const RunSummary& run, const OccupancyGrid& truth, const Targets& targets) {
  if (run.true_path.empty() || !run.last_true) throw EvaluationError("the run has no TRUE_POSE: cannot tell where home is");
  if (!run.final_map) throw EvaluationError("the run has no decodable SLAM_MAP");
  RunEvaluation e;
  e.completed = run.completed();
  e.failed = run.failed();
  e.home = run.true_path.front().pose;
  e.final_true_pose = run.last_true->pose;
  e.home_distance = distance(*e.home, *e.final_true_pose);
  if (run.true_at_completed) e.home_distance_at_completed = distance(*e.home, run.true_at_completed->pose);
  if (run.last_slam) e.slam_error_at_end = distance(run.last_slam->pose, *e.final_true_pose);
  e.coverage = compute_coverage(truth, {e.home->x, e.home->y}, *run.final_map);
  for (size_t i = 1; i < run.true_path.size(); ++i) {
    const double step = distance(run.true_path[i - 1].pose, run.true_path[i].pose);
    // The teleport's jump is not driven: skip it (a step far beyond the robot's top speed).
    const double dt = static_cast<double>(run.true_path[i].utime - run.true_path[i - 1].utime) * 1e-6;
    if (run.teleported() && step > 0.2 + 2.0 * std::max(0.0, dt)) continue;
    e.driven_distance += step;
  }
  e.driven_distance += distance(run.true_path.back().pose, *e.final_true_pose);
  if (run.completed()) {
    if (run.exploring_us >= 0) e.exploring_s = static_cast<double>(run.completed_us - run.exploring_us) * 1e-6;
    e.total_s = static_cast<double>(run.completed_us - run.first_event_us) * 1e-6;
  }
  e.explored_ok = e.coverage.explored_share >= targets.min_explored_share;
  e.home_ok = *e.home_distance <= targets.max_home_distance;
  return e;
}

}  // namespace botlab::evaluation
