#include "slam/slam_system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/time.hpp"

namespace botlab::slam {

const char* mode_name(Mode mode) {
  switch (mode) {
    case Mode::kMappingOnly: return "mapping_only";
    case Mode::kActionOnly: return "action_only";
    case Mode::kLocalizationOnly: return "localization_only";
    case Mode::kFullSlam: return "full_slam";
    case Mode::kIdle: return "idle";
    case Mode::kInvalid: break;
  }
  return "invalid";
}

namespace {

ScanMatcherConfig matcher_config(const ScanMatchParams& m) {
  return {m.window_xy, m.window_theta, 0.0, m.levels, m.sigma, m.min_score, m.refine_iterations,
          m.min_information_ratio, m.jump_margin};
}

/// How often the first scan of a new map is integrated (mapping.anchor_first_scan): enough hits
/// for its walls to be obstacles for the sensor model.
int anchor_repeats(const SlamParams& p) {
  if (!p.mapping.anchor_first_scan) return 1;
  return std::max(1, p.sensor.occupied_threshold / std::max(1, p.mapping.hit_odds) + 1);
}

}  // namespace

void validate(const SlamParams& p) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("slam parameter " + what); };
  const auto& m = p.mapping;
  if (!(m.meters_per_cell > 0.0) || !std::isfinite(m.meters_per_cell)) fail("mapping.meters_per_cell must be > 0");
  if (!(m.width_m > 0.0) || !(m.height_m > 0.0) || !std::isfinite(m.width_m) || !std::isfinite(m.height_m))
    fail("mapping.width_m and height_m must be > 0");
  if (m.width_m / m.meters_per_cell * (m.height_m / m.meters_per_cell) > 2.0e8) fail("mapping: grid has too many cells");
  if (m.hit_odds < 0 || m.hit_odds > 127 || m.miss_odds < 0 || m.miss_odds > 127) fail("mapping.hit_odds/miss_odds must be in 0..127");
  if (!(m.max_laser_distance > 0.0) || !(m.min_laser_distance >= 0.0) || m.min_laser_distance >= m.max_laser_distance)
    fail("mapping: need 0 <= min_laser_distance < max_laser_distance");
  if (!std::isfinite(m.origin_x) || !std::isfinite(m.origin_y)) fail("mapping.origin must be finite");
  if (!(m.grow_step_m > 0.0) || !(m.max_size_m > 0.0) || !std::isfinite(m.grow_step_m) || !std::isfinite(m.max_size_m))
    fail("mapping.grow_step_m and max_size_m must be > 0");
  const auto& a = p.action;
  if (!(a.k1 >= 0.0) || !(a.k2 >= 0.0) || !(a.min_dist >= 0.0) || !(a.min_theta >= 0.0) || !(a.min_sigma_rot >= 0.0) ||
      !(a.min_sigma_trans >= 0.0) || !(a.sigma_xy >= 0.0))
    fail("action: k1, k2, min_dist, min_theta and the sigma floors must be >= 0");
  const auto& s = p.sensor;
  if (!(s.sigma_hit > 0.0)) fail("sensor.sigma_hit must be > 0");
  if (s.search_range < 0 || s.search_range > 255) fail("sensor.search_range must be in 0..255");
  if (s.ray_stride < 1) fail("sensor.ray_stride must be >= 1");
  if (s.occupied_threshold < -128 || s.occupied_threshold > 127) fail("sensor.occupied_threshold must be in -128..127");
  if (!(s.likelihood_scale > 0.0) || !(s.localization_likelihood_scale > 0.0) || !(s.far_distance >= 0.0)) fail("sensor.likelihood_scale must be > 0, far_distance >= 0");
  const auto& f = p.filter;
  if (f.num_particles < 1 || f.num_particles > 1000000) fail("filter.num_particles must be in 1..1000000");
  if (!(f.reinvigorate_fraction >= 0.0 && f.reinvigorate_fraction <= 1.0)) fail("filter.reinvigorate_fraction must be in 0..1");
  if (!(f.estimate_radius > 0.0)) fail("filter.estimate_radius must be > 0");
  if (!(f.resample_threshold >= 0.0 && f.resample_threshold <= 1.0)) fail("filter.resample_threshold must be in 0..1");
  const auto& r = p.relocalization;
  if (r.num_particles < 1 || r.num_particles > 1000000) fail("relocalization.num_particles must be in 1..1000000");
  if (!(r.likelihood_scale > 0.0)) fail("relocalization.likelihood_scale must be > 0");
  if (!(r.sigma_scale >= 1.0) || !(r.converged_spread > 0.0) || !(r.converged_heading_spread > 0.0))
    fail("relocalization: sigma_scale >= 1 and positive convergence bounds");
  if (!(p.max_odometry_gap > 0.0)) fail("max_odometry_gap must be > 0");
  if (!(p.max_clock_jump > 0.0)) fail("max_clock_jump must be > 0");
  if (p.clock_jump_confirmations < 1) fail("clock_jump_confirmations must be >= 1");
  const auto& sm = p.scan_match;
  if (!(sm.window_xy >= 0.0) || !(sm.window_theta >= 0.0) || sm.window_xy > 10.0 || sm.window_theta > 3.2)
    fail("scan_match: windows must be in 0..10 m and 0..3.2 rad");
  if (!(sm.sigma > 0.0) || sm.levels < 0 || sm.levels > 8 || sm.refine_iterations < 0 || sm.refine_iterations > 1000)
    fail("scan_match: sigma > 0, levels in 0..8, refine_iterations in 0..1000");
  if (sm.occupied_threshold < 0 || sm.occupied_threshold > 127) fail("scan_match.occupied_threshold must be in 0..127");
  if (!(sm.min_score >= 0.0 && sm.min_score <= 1.0) || !(sm.min_information_ratio >= 0.0 && sm.min_information_ratio <= 1.0))
    fail("scan_match: min_score and min_information_ratio must be in 0..1");
  if (!(sm.jump_margin >= 0.0 && sm.jump_margin <= 1.0)) fail("scan_match: jump_margin must be in 0..1");
  if (!(sm.max_correction_xy >= 0.0 && sm.max_correction_xy <= 10.0) ||
      !(sm.free_correction_gain >= 0.0 && sm.free_correction_gain <= 1.0))
    fail("scan_match: max_correction_xy must be in 0..10 m and free_correction_gain in 0..1");
  if (!(sm.draw_sigma_xy >= 0.0) || !(sm.draw_sigma_theta >= 0.0) || !(sm.proposal_sigma_xy >= 0.0) ||
      !(sm.proposal_sigma_theta >= 0.0))
    fail("scan_match: noise parameters must be >= 0");
}

SlamSystem::SlamSystem(const SlamParams& params, Mode mode)
    : params_(params),
      mode_(mode),
      mapper_(params.mapping, {params.lidar_offset_x, params.lidar_offset_y, params.lidar_offset_yaw}),
      action_(params.action),
      sensor_(params.sensor, params.mapping, {params.lidar_offset_x, params.lidar_offset_y, params.lidar_offset_yaw}),
      filter_(params.filter),
      matcher_(matcher_config(params.scan_match)),
      graph_(params.pose_graph, matcher_config(params.scan_match), params.mapping.meters_per_cell,
             params.sensor.search_range),
      odometry_gate_(params.max_clock_jump, params.clock_jump_confirmations),
      external_gate_(params.max_clock_jump, params.clock_jump_confirmations),
      scan_gate_(params.max_clock_jump, params.clock_jump_confirmations) {
  validate(params);
  map_ = Mapper::make_grid(params.mapping);
  set_fields();
}

void SlamSystem::reset(Mode mode, bool retain_pose) {
  mode_ = mode;
  if (retain_pose) {
    initial_pose_ = pose_.pose;
  } else {
    initial_pose_.reset();  // the odometry pose at the next scan
  }
  started_ = false;
  relocalizing_ = false;
  action_.reset();
  last_scan_time_ = INT64_MIN;
  // The map stays for the modes that use one: localization (on the map given or the map built
  // so far, now fixed) and full SLAM continuing on a given map or with the pose retained.
  // Anything else starts a new, empty map.
  const bool keep_map = mode == Mode::kLocalizationOnly || (mode == Mode::kFullSlam && (map_fixed_ || retain_pose));
  if (keep_map) {
    if (mode == Mode::kLocalizationOnly && !map_fixed_) {
      map_fixed_ = true;
      set_fields();  // the likelihood fields of the map as it stands
    }
  } else {
    map_fixed_ = false;
    map_ = Mapper::make_grid(params_.mapping);
    map_new_ = true;
    graph_.clear();
    graph_owns_map_ = true;
    set_fields();
  }
}

void SlamSystem::set_map(const OccupancyGrid& map) {
  if (map.empty()) throw std::invalid_argument("set_map: empty map");
  map_ = map;
  map_fixed_ = true;
  map_new_ = false;
  graph_.clear();
  graph_owns_map_ = false;  // the graph has none of the given map's scans
  set_fields();
}

void SlamSystem::set_initial_pose(const Pose2D& pose) { initial_pose_ = pose; }

void SlamSystem::resume_from(const Pose2D& pose, const Pose2D& odometry_then) { resume_.emplace(pose, odometry_then); }

void SlamSystem::request_relocalization() { reloc_requested_ = true; }

bool SlamSystem::add_gated(PoseBuffer& buffer, StampGate& gate, const StampedPose& pose, int64_t arrival_utime) {
  if (!params_.plausible.pose(pose.pose.x, pose.pose.y, pose.pose.theta)) {
    ++counters_.implausible;
    return false;
  }
  switch (gate.check(pose.utime, arrival_utime)) {
    case StampGate::Verdict::kReject:
      ++counters_.clock_rejected;
      return false;
    case StampGate::Verdict::kJump:
      // A new time base (clock reset, new timesync): what is buffered, and the last scan's time,
      // belong to the old one.
      ++counters_.clock_resets;
      buffer.clear();
      last_scan_time_ = INT64_MIN;
      break;
    case StampGate::Verdict::kAccept: break;
  }
  return buffer.add(pose);
}

bool SlamSystem::add_odometry(const StampedPose& odometry, int64_t arrival_utime) {
  if (!add_gated(odometry_, odometry_gate_, odometry, arrival_utime)) {
    ++counters_.odometry_rejected;
    return false;
  }
  return true;
}

bool SlamSystem::add_external_pose(const StampedPose& pose, int64_t arrival_utime) {
  if (!add_gated(external_, external_gate_, pose, arrival_utime)) {
    ++counters_.poses_rejected;
    return false;
  }
  return true;
}

bool SlamSystem::admit_scan(const LaserScan& scan, int64_t arrival_utime) {
  switch (scan_gate_.check(scan.end_time(), arrival_utime)) {
    case StampGate::Verdict::kReject:
      ++counters_.clock_rejected;
      return false;
    case StampGate::Verdict::kJump:
      last_scan_time_ = INT64_MIN;  // the scans moved to a new time base (counted by the pose gates)
      return true;
    case StampGate::Verdict::kAccept: break;
  }
  return true;
}

bool SlamSystem::ready(const LaserScan& scan) const {
  const PoseBuffer& buf = mode_ == Mode::kMappingOnly ? external_ : odometry_;
  return !buf.empty() && buf.newest() >= scan.end_time();
}

void SlamSystem::start_filter(const Pose2D& pose) {
  sensor_.set_likelihood_scale(mode_ == Mode::kLocalizationOnly ? params_.sensor.localization_likelihood_scale
                                                                 : params_.sensor.likelihood_scale);
  if (reloc_requested_ && map_fixed_) {
    reloc_requested_ = false;
    if (filter_.initialize_uniform(map_, params_.relocalization.num_particles)) {
      relocalizing_ = true;
      sensor_.set_likelihood_scale(params_.relocalization.likelihood_scale);
      reloc_ = RelocalizationResult{};
      return;
    }
  }
  filter_.initialize_at(pose, params_.filter.num_particles);
}

void SlamSystem::map_scan(const LaserScan& scan, const StampedPose& prev, const StampedPose& cur) {
  if (map_fixed_ && mode_ != Mode::kFullSlam) return;
  if (mode_ == Mode::kLocalizationOnly) return;
  const int repeats = map_new_ && mode_ == Mode::kFullSlam ? anchor_repeats(params_) : 1;
  map_new_ = false;
  bool grew = false;
  for (int i = 0; i < repeats; ++i) {
    mapper_.update(map_, scan, prev, cur);  // the same cells each time
    grew = grew || mapper_.grew();
  }
  counters_.map_growths += grew ? 1 : 0;
  counters_.clipped_scans = mapper_.clipped_scans();
  if (mode_ != Mode::kFullSlam) return;
  if (grew) {
    set_fields();  // cells moved: the likelihood fields anew
  } else {
    sensor_.update_map(map_, mapper_.changed());
    if (own_match_field()) {
      if (match_field_.width() != map_.width() || match_field_.height() != map_.height()) {
        match_field_.compute(map_, params_.scan_match.occupied_threshold, params_.sensor.search_range);
      } else {
        match_field_.update(map_, mapper_.changed());
      }
    }
  }
}

bool SlamSystem::process_scan(const LaserScan& scan) {
  ++counters_.scans;
  if (mode_ == Mode::kIdle || mode_ == Mode::kInvalid) return false;
  if (scan.ranges.empty() || scan.ranges.size() != scan.thetas.size()) {
    ++counters_.skipped_empty;
    return false;
  }
  for (float r : scan.ranges) {
    if (classify_range(r, 0.0, 1e30) == RayClass::kInvalid) ++counters_.invalid_rays;
  }
  const int64_t t = scan.end_time();
  if (t <= last_scan_time_) {
    ++counters_.skipped_out_of_order;
    return false;
  }
  const auto gap = static_cast<int64_t>(params_.max_odometry_gap * 1e6);

  if (mode_ == Mode::kMappingOnly) {
    const auto p = external_.at(t, gap);
    if (!p) {
      ++counters_.skipped_no_pose;
      return false;
    }
    const StampedPose cur{t, *p};
    StampedPose prev = cur;
    if (started_) {
      prev = pose_;
    } else if (const auto s = external_.at(scan.start_time(), gap)) {
      prev = {scan.start_time(), *s};
    }
    map_scan(scan, prev, cur);
    pose_ = cur;
    started_ = true;
    last_scan_time_ = t;
    ++counters_.updates;
    return true;
  }

  const auto odom = odometry_.at(t, gap);
  if (!odom) {
    ++counters_.skipped_no_pose;
    return false;
  }
  const StampedPose cur_odom{t, *odom};
  if (!started_) {
    if (resume_) {
      initial_pose_ = compose(resume_->first, relative(resume_->second, cur_odom.pose));
      resume_.reset();
    }
    // Without a given start the map frame is the odometry frame: the robot may have driven since
    // odometry started (the controller follows odometry until the first SLAM pose), and SLAM_POSE
    // must not jump from MBOT_ODOMETRY by what it drove.
    const Pose2D start = initial_pose_ ? *initial_pose_ : cur_odom.pose;
    if (!initial_pose_) recenter_new_map(start);
    start_filter(start);
    action_.reset();
    action_.update_odometry(cur_odom.pose);
    pose_ = filter_pose_ = {t, start};
    // The first scan's own motion: odometry at its first ray, mapped onto the initial pose.
    StampedPose prev_odom = cur_odom;
    if (const auto s = odometry_.at(scan.start_time(), gap); s && scan.start_time() < t) {
      prev_odom = {scan.start_time(), *s};
    }
    started_ = true;
    last_scan_time_ = t;
    ++counters_.updates;
    if (relocalizing_) {
      prev_odom_ = prev_odom;
      run_filter(scan, prev_odom, cur_odom);
    } else {
      const StampedPose prev{prev_odom.utime, compose(start, relative(cur_odom.pose, prev_odom.pose))};
      map_scan(scan, prev, pose_);
      if (graph_on()) add_graph_node();
    }
    prev_odom_ = cur_odom;
    return true;
  }
  const StampedPose prev_pose = pose_;
  const int64_t updates_before = counters_.filter_updates;
  run_filter(scan, prev_odom_, cur_odom);
  map_scan(scan, prev_pose, pose_);
  if (graph_on()) {
    if (counters_.filter_updates > updates_before) {
      add_graph_node();
    } else {
      graph_.add_rays(mapper_.rays());
    }
  }
  prev_odom_ = cur_odom;
  last_scan_time_ = t;
  ++counters_.updates;
  return true;
}

void SlamSystem::run_filter(const LaserScan& scan, const StampedPose& odom_prev, const StampedPose& odom_cur) {
  const int64_t t = odom_cur.utime;
  const Pose2D odom_ref = action_.reference();
  const bool moved = action_.update_odometry(odom_cur.pose);
  if (relocalizing_) {
    const auto& rp = params_.relocalization;
    sensor_.prepare_scan(scan, odom_prev, odom_cur);
    if (sensor_.num_rays() == 0) return;
    if (reloc_.updates == 0) reloc_.started = t;
    if (reloc_.updates > 0) filter_.resample();
    if (moved) filter_.predict(action_);
    if (reloc_.updates > 0) filter_.jitter(rp.jitter_xy, rp.jitter_theta);
    const double scale = std::max(1.0, rp.sigma_scale * std::pow(0.8, reloc_.updates));
    filter_.weight(sensor_, scale);
    ++reloc_.updates;
    ++counters_.filter_updates;
    const Spread spread = filter_.spread();
    pose_ = filter_pose_ = {t, filter_.estimate()};
    if (reloc_.updates >= rp.min_updates && scale <= 1.0 && spread.position < rp.converged_spread &&
        spread.heading < rp.converged_heading_spread) {
      reloc_.converged = true;
      reloc_.utime = t;
      reloc_.pose = pose_.pose;
      relocalizing_ = false;
      filter_.resample(params_.filter.num_particles);
      sensor_.set_likelihood_scale(mode_ == Mode::kLocalizationOnly ? params_.sensor.localization_likelihood_scale
                                                                     : params_.sensor.likelihood_scale);
    }
    return;
  }
  if (!moved) {
    // Below the motion thresholds the filter waits; the pose follows odometry meanwhile.
    pose_ = {t, compose(filter_pose_.pose, relative(action_.reference(), odom_cur.pose))};
    return;
  }
  ++counters_.filter_updates;
  const bool resample =
      filter_.effective_sample_size() < params_.filter.resample_threshold * filter_.size() + 1e-9;
  if (resample) filter_.resample();
  const bool matching = mode_ == Mode::kFullSlam && (params_.scan_match.odometry || params_.scan_match.proposal);
  if (matching) {
    sensor_.prepare_scan(scan, odom_prev, odom_cur);
    match_odometry(odom_ref, odom_cur.pose);
  }
  if (matching && params_.scan_match.odometry && last_match_.found) {
    filter_.draw_around(matched_, params_.scan_match.draw_sigma_xy, params_.scan_match.draw_sigma_theta);
  } else {
    filter_.predict(action_);
  }
  if (matching && params_.scan_match.proposal && last_match_.found) refine_particles();
  if (mode_ == Mode::kActionOnly) {
    filter_.uniform_weights();
    filter_pose_ = {t, filter_.estimate()};
    pose_ = filter_pose_;
    return;
  }
  if (!matching) sensor_.prepare_scan(scan, odom_prev, odom_cur);
  if (sensor_.num_rays() > 0) {
    filter_.weight(sensor_, 1.0, !resample);
  } else {
    ++counters_.skipped_empty;
    filter_.uniform_weights();
  }
  filter_pose_ = {t, filter_.estimate()};
  pose_ = filter_pose_;
  if (sensor_.num_rays() > 0 && (map_fixed_ || params_.filter.reinvigorate_in_slam) && mode_ != Mode::kActionOnly) {
    quality_ = filter_.quality(sensor_);
    if (quality_ < params_.filter.quality_threshold && map_fixed_) {
      counters_.reinvigorations += filter_.reinvigorate(map_, params_.filter.reinvigorate_fraction) > 0 ? 1 : 0;
    }
  }
}

}  // namespace botlab::slam

namespace botlab::slam {

bool SlamSystem::own_match_field() const {
  return mode_ == Mode::kFullSlam && (params_.scan_match.odometry || params_.scan_match.proposal) &&
         params_.scan_match.occupied_threshold != params_.sensor.occupied_threshold;
}

void SlamSystem::set_fields() {
  sensor_.set_map(map_);
  if (own_match_field()) {
    match_field_.compute(map_, params_.scan_match.occupied_threshold, params_.sensor.search_range);
  } else {
    match_field_ = ObstacleDistanceField{};
  }
}

void SlamSystem::match_odometry(const Pose2D& odom_ref, const Pose2D& odom_cur) {
  last_match_ = ScanMatchResult{};
  const Pose2D predicted = compose(filter_pose_.pose, relative(odom_ref, odom_cur));
  last_match_.pose = predicted;
  sensor_.ray_ends(points_);
  if (points_.empty() || !sensor_.has_map()) return;
  matcher_.set_field(own_match_field() ? &match_field_ : &sensor_.field(), sensor_.origin_x(), sensor_.origin_y(),
                     sensor_.meters_per_cell());
  last_match_ = matcher_.match(points_, predicted);
  if (!last_match_.found) {
    ++counters_.scan_match_rejected;
    return;
  }
  Pose2D matched = last_match_.pose;
  const ScanMatchParams& sm = params_.scan_match;
  if (last_match_.degenerate) {
    // Keep the odometry's position along the weak direction, the match across it.
    const double dx = matched.x - predicted.x, dy = matched.y - predicted.y;
    const double along = dx * last_match_.weak_x + dy * last_match_.weak_y;
    matched.x -= along * last_match_.weak_x;
    matched.y -= along * last_match_.weak_y;
    ++counters_.scan_match_degenerate;
  } else {
    ++counters_.scan_matched;
  }
  if (sm.max_correction_xy > 0.0 && last_match_.score - last_match_.initial_score < sm.free_correction_gain) {
    const double ex = matched.x - predicted.x, ey = matched.y - predicted.y, e = std::hypot(ex, ey);
    if (e > sm.max_correction_xy) {
      matched.x = predicted.x + ex * sm.max_correction_xy / e;
      matched.y = predicted.y + ey * sm.max_correction_xy / e;
    }
  }
  matched_ = matched;
}

void SlamSystem::recenter_new_map(const Pose2D& start) {
  // A new, empty map is placed around the start as the configured grid lies around the origin
  // (odometry that starts far from its origin would otherwise make the map grow, or clip, towards it).
  if (!map_new_ || map_fixed_ || mode_ == Mode::kLocalizationOnly) return;
  const double res = map_.meters_per_cell();
  const double dx = std::round(start.x / res) * res, dy = std::round(start.y / res) * res;
  if (dx == 0.0 && dy == 0.0) return;
  MappingParams shifted = params_.mapping;
  shifted.origin_x += dx;
  shifted.origin_y += dy;
  map_ = Mapper::make_grid(shifted);
  set_fields();
}

bool SlamSystem::graph_on() const {
  return params_.pose_graph.enabled && mode_ == Mode::kFullSlam && graph_owns_map_ && !map_fixed_ && !relocalizing_;
}

void SlamSystem::add_graph_node() {
  if (!graph_.add_node(pose_.utime, pose_.pose, mapper_.rays())) return;
  // The optimised graph moved: the particles and the pose follow the newest node (one rigid
  // correction), so that the front end continues in the graph's frame, and the map is drawn anew.
  const Pose2D before = pose_.pose;
  const Pose2D after = graph_.correction(before);
  const auto move = [&](Pose2D& p) { p = compose(after, relative(before, p)); };
  filter_.refine_each(move);
  move(matched_);
  move(filter_pose_.pose);
  pose_.pose = after;
  graph_.front_end_corrected();
  redraw_map_from_graph();
}

void SlamSystem::redraw_map_from_graph() {
  OccupancyGrid fresh(map_.width(), map_.height(), map_.meters_per_cell(), map_.origin_x(), map_.origin_y(), 0);
  Mapper drawer(params_.mapping, {params_.lidar_offset_x, params_.lidar_offset_y, params_.lidar_offset_yaw});
  std::vector<AdjustedRay> rays;
  for (size_t k = 0; k < graph_.size(); ++k) {
    graph_.rays_in_world(k, rays);
    for (int r = 0; r < (k == 0 ? anchor_repeats(params_) : 1); ++r) drawer.add_rays(fresh, rays);
  }
  map_ = std::move(fresh);
  set_fields();
}

void SlamSystem::refine_particles() {
  filter_.refine_each([this](Pose2D& pose) { pose = matcher_.refine_pose(points_, pose); });
  filter_.jitter(params_.scan_match.proposal_sigma_xy, params_.scan_match.proposal_sigma_theta);
}

}  // namespace botlab::slam
