#include "planning/exploration.hpp"

#include <mbot_lcm_msgs/exploration_status_t.hpp>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

#include "common/time.hpp"

namespace botlab::planning {

using mbot_lcm_msgs::exploration_status_t;
static_assert(static_cast<int8_t>(ExplorationState::kInitializing) == exploration_status_t::STATE_INITIALIZING);
static_assert(static_cast<int8_t>(ExplorationState::kExploringMap) == exploration_status_t::STATE_EXPLORING_MAP);
static_assert(static_cast<int8_t>(ExplorationState::kReturningHome) == exploration_status_t::STATE_RETURNING_HOME);
static_assert(static_cast<int8_t>(ExplorationState::kCompleted) == exploration_status_t::STATE_COMPLETED_EXPLORATION);
static_assert(static_cast<int8_t>(ExplorationState::kFailed) == exploration_status_t::STATE_FAILED_EXPLORATION);
static_assert(static_cast<int8_t>(ExplorationStatusCode::kInProgress) == exploration_status_t::STATUS_IN_PROGRESS);
static_assert(static_cast<int8_t>(ExplorationStatusCode::kComplete) == exploration_status_t::STATUS_COMPLETE);
static_assert(static_cast<int8_t>(ExplorationStatusCode::kFailed) == exploration_status_t::STATUS_FAILED);

namespace {
int64_t seconds_us(double s) { return static_cast<int64_t>(std::llround(s * 1e6)); }
}  // namespace

const char* to_string(ExplorationState state) {
  switch (state) {
    case ExplorationState::kInitializing: return "INITIALIZING";
    case ExplorationState::kExploringMap: return "EXPLORING_MAP";
    case ExplorationState::kReturningHome: return "RETURNING_HOME";
    case ExplorationState::kCompleted: return "COMPLETED_EXPLORATION";
    case ExplorationState::kFailed: return "FAILED_EXPLORATION";
  }
  return "?";
}

ExplorationStateMachine::ExplorationStateMachine(ExplorationParams params, SearchParams search)
    : params_(params), planner_(search) {
  // The robot itself may stray a little too close to an obstacle (controller error, a newly seen
  // wall): let it escape to clearance rather than declare every frontier unreachable.
  search.start_escape_radius = std::max(search.start_escape_radius, params_.start_escape_radius);
  planner_.set_params(search);
}

void ExplorationStateMachine::emit(ExplorationOutput& out, int64_t now, ExplorationStatusCode code) {
  out.statuses.push_back(ExplorationStatusUpdate{now, state_, code});
  last_status_us_ = now;
  status_sent_ = true;
}

void ExplorationStateMachine::enter(ExplorationState next, ExplorationOutput& out, int64_t now) {
  emit(out, now, ExplorationStatusCode::kComplete);  // the state we leave has finished
  out.log.push_back(fmt::format("{} -> {}", to_string(state_), to_string(next)));
  state_ = next;
  phase_ = Phase::kSelect;
  path_active_ = false;
  if (state_ == ExplorationState::kCompleted) {
    emit(out, now, ExplorationStatusCode::kComplete);
  }
}

void ExplorationStateMachine::fail(const std::string& reason, ExplorationOutput& out, int64_t now) {
  failure_reason_ = reason;
  out.log.push_back(fmt::format("{} -> FAILED_EXPLORATION: {}", to_string(state_), reason));
  emit(out, now, ExplorationStatusCode::kFailed);
  state_ = ExplorationState::kFailed;
  path_active_ = false;
  emit(out, now, ExplorationStatusCode::kFailed);
}

void ExplorationStateMachine::return_home_to(const Pose2D& home) {
  home_ = home;
  return_home_only_ = true;
}

ExplorationOutput ExplorationStateMachine::update(const ExplorationInput& in) {
  ExplorationOutput out;
  const int64_t now = in.now_us;
  bool map_changed = false;
  if (in.map != nullptr && !in.map->empty()) {
    map_ = *in.map;
    planner_.set_map(map_);
    have_map_ = true;
    map_changed = true;
  }
  if (in.pose) {
    if (std::isfinite(in.pose->x) && std::isfinite(in.pose->y) && std::isfinite(in.pose->theta)) {
      pose_ = in.pose;
      if (!still_pose_ || distance(*pose_, *still_pose_) > params_.home_still_distance ||
          std::abs(angle_diff(pose_->theta, still_pose_->theta)) > params_.home_still_heading_deg * std::numbers::pi / 180.0) {
        still_pose_ = pose_;
        still_since_us_ = now;
      }
    } else {
      ++dropped_poses_;
      out.log.push_back("dropped a non-finite pose");
    }
  }
  for (int64_t t : in.confirmations) {
    if (path_active_ && t == path_.utime && !confirmed_) {
      confirmed_ = true;
    }
  }

  if (state_ == ExplorationState::kInitializing && have_map_ && pose_ && !map_has_free_space_near(*pose_)) {
    if (map_changed) {
      out.log.push_back("waiting for a map with free space around the robot");
    }
  } else if (state_ == ExplorationState::kInitializing && have_map_ && pose_) {
    if (!return_home_only_) home_ = pose_;
    out.log.push_back(fmt::format("home is ({:.3f}, {:.3f})", home_->x, home_->y));
    enter(return_home_only_ ? ExplorationState::kReturningHome : ExplorationState::kExploringMap, out, now);
  }
  if (state_ == ExplorationState::kExploringMap) {
    step_exploring(out, now, map_changed);
  }
  if (state_ == ExplorationState::kReturningHome) {
    step_returning(out, now, map_changed);
  }

  if (path_active_ && !confirmed_ && !out.path && now - last_send_us_ >= seconds_us(params_.resend_period_s)) {
    out.path = path_;
    last_send_us_ = now;
  }
  if (!status_sent_ || now - last_status_us_ >= seconds_us(params_.status_period_s)) {
    const ExplorationStatusCode code = state_ == ExplorationState::kCompleted ? ExplorationStatusCode::kComplete
                                       : state_ == ExplorationState::kFailed  ? ExplorationStatusCode::kFailed
                                                                              : ExplorationStatusCode::kInProgress;
    emit(out, now, code);
  }
  return out;
}

bool ExplorationStateMachine::plan_and_send(const Pose2D& goal, ExplorationOutput& out, int64_t now,
                                            std::string* reason) {
  PlanResult r = planner_.plan(*pose_, goal);
  if (!r.ok()) {
    if (reason) {
      *reason = r.reason;
    }
    return false;
  }
  path_.utime = now;
  path_.poses = std::move(r.path);
  path_active_ = true;
  confirmed_ = false;
  last_send_us_ = now;
  drive_start_us_ = now;
  progress_pose_ = *pose_;
  progress_us_ = now;
  out.path = path_;
  return true;
}

bool ExplorationStateMachine::map_has_free_space_near(const Pose2D& p) const {
  // A first map published before any scan was integrated is all unknown: exploring it would end
  // at once. Wait for free cells within 0.3 m of the robot.
  const Cell c = map_.world_to_cell(p.x, p.y);
  const int r = std::max(1, static_cast<int>(std::ceil(0.3 / map_.meters_per_cell())));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (dx * dx + dy * dy <= r * r && map_.in_bounds(c.x + dx, c.y + dy) && map_(c.x + dx, c.y + dy) < 0) {
        return true;
      }
    }
  }
  return false;
}

bool ExplorationStateMachine::stalled(int64_t now) {
  if (!path_active_ || !confirmed_) {
    progress_us_ = now;  // the clock starts once the controller has the path
    progress_pose_ = *pose_;
    return false;
  }
  if (distance(*pose_, progress_pose_) >= params_.stall_distance) {
    progress_pose_ = *pose_;
    progress_us_ = now;
    return false;
  }
  return now - progress_us_ > seconds_us(params_.stall_time_s);
}

bool ExplorationStateMachine::remaining_path_valid() const {
  if (!pose_ || path_.poses.empty()) {
    return false;
  }
  // From the robot, along the rest of the path: skip the waypoints before the nearest segment.
  const auto& p = path_.poses;
  size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    const double ax = p[i].x, ay = p[i].y, bx = p[i + 1].x, by = p[i + 1].y;
    const double vx = bx - ax, vy = by - ay;
    const double len2 = vx * vx + vy * vy;
    double t = len2 > 0 ? ((pose_->x - ax) * vx + (pose_->y - ay) * vy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double d = std::hypot(ax + t * vx - pose_->x, ay + t * vy - pose_->y);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  std::vector<Pose2D> rest{*pose_};
  rest.insert(rest.end(), p.begin() + static_cast<std::ptrdiff_t>(std::min(best + 1, p.size() - 1)), p.end());
  return planner_.is_path_valid(rest);
}

void ExplorationStateMachine::select_target(ExplorationOutput& out, int64_t now) {
  frontiers_ = find_frontiers(map_, planner_, *pose_, FrontierParams{params_.min_frontier_cells});
  struct Candidate {
    double distance;
    const Frontier* frontier;
  };
  std::vector<Candidate> candidates;
  int exhausted = 0;
  for (const Frontier& f : frontiers_) {
    bool is_exhausted = false;
    if (f.target_cell) {
      for (const Point2& v : visited_) {
        if (std::hypot(v.x - f.target.x, v.y - f.target.y) <= params_.revisit_radius) {
          is_exhausted = true;
          break;
        }
      }
    }
    if (is_exhausted) {
      ++exhausted;
      continue;
    }
    candidates.push_back({std::hypot(f.centroid.x - pose_->x, f.centroid.y - pose_->y), &f});
  }
  if (candidates.empty()) {
    out.log.push_back(fmt::format("no frontier left ({} found, {} exhausted after scanning their targets)",
                                  frontiers_.size(), exhausted));
    enter(ExplorationState::kReturningHome, out, now);
    return;
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  std::string reasons;
  for (const Candidate& c : candidates) {
    const Frontier& f = *c.frontier;
    std::string why;
    if (!f.target_cell) {
      why = "no reachable cell";
    } else if (f.target_to_frontier > params_.max_target_to_frontier) {
      why = fmt::format("nearest reachable cell is {:.2f} m from it", f.target_to_frontier);
    } else {
      const Pose2D goal{f.target.x, f.target.y, std::atan2(f.target.y - pose_->y, f.target.x - pose_->x)};
      if (plan_and_send(goal, out, now, &why)) {
        target_ = goal;
        phase_ = Phase::kDriving;
        out.log.push_back(fmt::format("frontier of {} cells at ({:.2f}, {:.2f}): target ({:.2f}, {:.2f}), {} waypoints",
                                      f.cells.size(), f.centroid.x, f.centroid.y, goal.x, goal.y,
                                      path_.poses.size()));
        return;
      }
    }
    if (reasons.size() < 600) {
      reasons += fmt::format("{}frontier at ({:.2f}, {:.2f}): {}", reasons.empty() ? "" : "; ", f.centroid.x,
                             f.centroid.y, why);
    }
  }
  fail(fmt::format("{} frontier(s) remain but none is reachable: {}", candidates.size(), reasons), out, now);
}

void ExplorationStateMachine::step_exploring(ExplorationOutput& out, int64_t now, bool map_changed) {
  if (phase_ == Phase::kDriving) {
    if (distance(*pose_, target_) <= params_.target_tolerance) {
      phase_ = Phase::kScanning;
      path_active_ = false;
      scan_until_us_ = now + seconds_us(params_.scan_time_s);
      out.log.push_back(fmt::format("reached ({:.2f}, {:.2f}); scanning for {:.1f} s", target_.x, target_.y,
                                    params_.scan_time_s));
    } else if (stalled(now) && distance(*pose_, target_) <= 3.0 * params_.target_tolerance) {
      phase_ = Phase::kScanning;  // the controller stopped close by: scan from here
      path_active_ = false;
      scan_until_us_ = now + seconds_us(params_.scan_time_s);
      out.log.push_back(fmt::format("stopped {:.2f} m from ({:.2f}, {:.2f}); scanning here", distance(*pose_, target_),
                                    target_.x, target_.y));
    } else if (now - drive_start_us_ > seconds_us(params_.drive_timeout_s) ||
               now - progress_us_ > seconds_us(params_.stall_time_s)) {
      out.log.push_back(fmt::format("gave up target ({:.2f}, {:.2f}) after {:.0f} s (stalled or timed out)",
                                    target_.x, target_.y, utime_to_seconds(now - drive_start_us_)));
      visited_.push_back({target_.x, target_.y});
      phase_ = Phase::kSelect;
    } else if (map_changed && !remaining_path_valid()) {
      std::string why;
      if (plan_and_send(target_, out, now, &why)) {
        out.log.push_back(fmt::format("map change blocked the path: re-planned, {} waypoints", path_.poses.size()));
      } else {
        out.log.push_back(fmt::format("map change blocked the path and re-planning failed ({}): new target", why));
        phase_ = Phase::kSelect;
      }
    }
  }
  if (phase_ == Phase::kScanning && now >= scan_until_us_) {
    visited_.push_back({target_.x, target_.y});
    phase_ = Phase::kSelect;
  }
  if (phase_ == Phase::kSelect) {
    path_active_ = false;
    select_target(out, now);
  }
}

double ExplorationStateMachine::still_for_s(int64_t now) const {
  return still_pose_ ? static_cast<double>(now - still_since_us_) * 1e-6 : 0.0;
}

void ExplorationStateMachine::step_returning(ExplorationOutput& out, int64_t now, bool map_changed) {
  // COMPLETED only once the robot has stopped at home: within the tolerance and still for the
  // dwell (a robot passing through, or still settling, is not done yet).
  if (distance(*pose_, *home_) <= params_.home_tolerance) {
    if (still_for_s(now) >= params_.home_dwell_s) {
      out.log.push_back(fmt::format("home reached: {:.3f} m from ({:.3f}, {:.3f}), still for {:.1f} s",
                                    distance(*pose_, *home_), home_->x, home_->y, still_for_s(now)));
      enter(ExplorationState::kCompleted, out, now);
      return;
    }
    if (!dwell_logged_) {
      out.log.push_back(fmt::format("within {:.3f} m of home: waiting for the robot to stop", distance(*pose_, *home_)));
      dwell_logged_ = true;
    }
  }
  const bool timed_out =
      path_active_ && (now - drive_start_us_ > seconds_us(params_.drive_timeout_s) || stalled(now));
  if (phase_ == Phase::kSelect || timed_out || (map_changed && !remaining_path_valid())) {
    if (phase_ == Phase::kSelect || timed_out) {
      if (home_attempts_ >= params_.max_home_attempts) {
        fail(fmt::format("home not reached after {} plans", home_attempts_), out, now);
        return;
      }
      ++home_attempts_;
    }
    std::string why;
    if (!plan_and_send(*home_, out, now, &why)) {
      fail("cannot plan home: " + why, out, now);
      return;
    }
    phase_ = Phase::kDriving;
    out.log.push_back(fmt::format("path home: {} waypoints", path_.poses.size()));
  }
}

}  // namespace botlab::planning
