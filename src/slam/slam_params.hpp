#pragma once
// Parameters of the SLAM system (report Table I and §II.C), one struct per concern, gathered in
// SlamParams (YAML section "slam"). Every default here is also in config/botlab.yaml.
#include <cstdint>
#include <string>

#include "common/plausibility.hpp"

namespace botlab::slam {

/// Occupancy grid geometry and the log-odds update (report §II.C.1, Alg. 1).
struct MappingParams {
  // The grid a new map starts with; with `grow` it is only the start: the map grows, by whole
  // cells and at least grow_step_m on a side, to hold every ray it is given, up to the area of a
  // max_size_m square (beyond that, rays are clipped and counted).
  double width_m = 20.0;           // grid extent, m
  double height_m = 20.0;
  double meters_per_cell = 0.025;  // docs/protocol.md §5 default
  double origin_x = -10.0;         // world position of cell (0, 0)'s corner
  double origin_y = -10.0;
  bool grow = true;
  double grow_step_m = 5.0;
  double max_size_m = 200.0;
  int hit_odds = 3;                // log-odds added to a ray's end cell
  int miss_odds = 2;               // log-odds removed from each cell a ray passes
  double max_laser_distance = 12.0;  // m; longer rays clear free space up to here, no hit
  double min_laser_distance = 0.1;   // m; shorter rays are ignored
  bool clear_beyond_max = true;      // trace free space along rays longer than max_laser_distance
  // A scan updates each cell at most once (a hit wins over a miss), as GMapping and Cartographer
  // do: evidence per cell then does not grow with the lidar's angular density (a log with every
  // sample kept made walls obstacles after two scans instead of seven).
  bool update_once_per_scan = true;
  // Full SLAM on a new map: the first scan is taken at the start pose, which is known, so it is
  // integrated until its hits are obstacles for the sensor model (sensor.occupied_threshold). Without
  // it the map has no obstacle for the first ~7 scans, the filter follows odometry meanwhile, and
  // whatever heading error odometry makes then rotates the whole map for good.
  bool anchor_first_scan = true;

  template <class V>
  void visit(V& v) {
    v("width_m", width_m, "grid width (m)");
    v("height_m", height_m, "grid height (m)");
    v("meters_per_cell", meters_per_cell, "cell size (m)");
    v("origin_x", origin_x, "x of the grid's lower-left corner (m)");
    v("origin_y", origin_y, "y of the grid's lower-left corner (m)");
    v("grow", grow, "the map grows to hold every ray (width_m x height_m is the start)");
    v("grow_step_m", grow_step_m, "least growth of a side that grows (m)");
    v("max_size_m", max_size_m, "the map grows up to the area of a square of this side (m)");
    v("hit_odds", hit_odds, "log-odds added where a ray ends (1..127)");
    v("miss_odds", miss_odds, "log-odds removed along a ray (1..127)");
    v("max_laser_distance", max_laser_distance, "rays are used up to this range (m)");
    v("min_laser_distance", min_laser_distance, "rays shorter than this are ignored (m)");
    v("clear_beyond_max", clear_beyond_max, "trace free space along rays beyond max_laser_distance");
    v("update_once_per_scan", update_once_per_scan, "a scan updates each cell at most once (a hit before a miss)");
    v("anchor_first_scan", anchor_first_scan, "full SLAM: a new map's first scan (at the known start pose) makes obstacles at once");
  }
};

/// Odometry action model, eqs. 21-29 and Table I.
struct ActionModelParams {
  double k1 = 0.02;         // rotational noise per unit of rotation
  double k2 = 0.005;        // translational noise per unit of translation
  double min_dist = 0.01;   // m; no update below this translation ...
  double min_theta = 0.01;  // rad; ... and this rotation
  double min_sigma_trans = 0.002;  // m; noise floor on translation (0 = pure report model)
  double min_sigma_rot = 0.005;   // rad; noise floor on rotations (0 = pure report model)
  double sigma_xy = 0.0;          // m; extra isotropic position noise per update (0 = report model)

  template <class V>
  void visit(V& v) {
    v("k1", k1, "rotational uncertainty (eqs. 27, 29)");
    v("k2", k2, "translational uncertainty (eq. 28)");
    v("min_dist", min_dist, "distance threshold for a motion update (m)");
    v("min_theta", min_theta, "angular threshold for a motion update (rad)");
    v("min_sigma_trans", min_sigma_trans, "floor on the translation std dev (m)");
    v("min_sigma_rot", min_sigma_rot, "floor on the rotation std devs (rad)");
    v("sigma_xy", sigma_xy, "extra isotropic position noise per motion update (m)");
  }
};

/// Likelihood-field sensor model, eqs. 30-31.
struct SensorModelParams {
  double sigma_hit = 0.05;    // m, std dev of the endpoint distance
  int occupied_threshold = 20;  // cells with log-odds above this are obstacles
  int search_range = 10;      // cells; nearest obstacle searched within this radius
  double far_distance = 0.3;  // m, the distance used when nothing lies within search_range
  int ray_stride = 1;         // use every n-th ray
  double likelihood_scale = 0.01;  // multiplies the log-likelihood while mapping (1 = eq. 31 exactly; tuned on drive_maze)
  double localization_likelihood_scale = 1.0;  // the same on a given, fixed map (localization-only)

  template <class V>
  void visit(V& v) {
    v("sigma_hit", sigma_hit, "std dev of the ray endpoint distance (m)");
    v("occupied_threshold", occupied_threshold, "log-odds above which a cell is an obstacle");
    v("search_range", search_range, "radius of the nearest-obstacle search (cells)");
    v("far_distance", far_distance, "distance assumed when no obstacle is within search_range (m)");
    v("ray_stride", ray_stride, "use every n-th ray of a scan");
    v("likelihood_scale", likelihood_scale, "factor on each scan's log-likelihood while the map is built (tempering)");
    v("localization_likelihood_scale", localization_likelihood_scale, "the same factor on a fixed map (localization-only)");
  }
};

/// Particle filter (Alg. 2) and reinvigoration.
struct ParticleFilterParams {
  int num_particles = 1000;
  int64_t seed = 1;              // RNG seed: the same seed gives the same run
  double quality_threshold = 0.15;  // reinvigorate below this quality (see ParticleFilter::quality)
  double quality_hit_distance = 0.1;  // m; a ray "fits" when its endpoint is this close to an obstacle
  double reinvigorate_fraction = 0.1;  // share of particles re-drawn in free space
  bool reinvigorate_in_slam = false;   // full SLAM's map is incomplete: reinvigoration off there
  double estimate_radius = 0.3;  // m; the pose is the weighted mean of particles this close to the best
  double resample_threshold = 0.5;  // resample when N_eff / N is below this (1 = every update, as in the report)

  template <class V>
  void visit(V& v) {
    v("num_particles", num_particles, "number of particles");
    v("seed", seed, "random seed");
    v("quality_threshold", quality_threshold, "reinvigorate when the quality drops below this");
    v("quality_hit_distance", quality_hit_distance, "endpoint distance counted as fitting the map (m)");
    v("reinvigorate_fraction", reinvigorate_fraction, "share of particles redrawn in free space");
    v("reinvigorate_in_slam", reinvigorate_in_slam, "also reinvigorate during full SLAM");
    v("estimate_radius", estimate_radius, "radius around the best particle for the pose mean (m)");
    v("resample_threshold", resample_threshold, "resample when N_eff/N drops below this (1 = always)");
  }
};

/// Global relocalization (report §II.E.2).
struct RelocalizationParams {
  int num_particles = 10000;
  double converged_spread = 0.05;       // m, weighted position std dev counted as converged
  // rad. The tempered likelihood (likelihood_scale) and the 0.02 rad roughening per update hold the
  // heading spread near 0.05 rad even at the right pose: with 0.05 here relocalization could run
  // for minutes without being declared (measured on a closed-loop log); localization sharpens the
  // heading after the switch.
  double converged_heading_spread = 0.1;
  double sigma_scale = 4.0;   // sensor sigma multiplier while global (annealed to 1)
  double jitter_xy = 0.02;    // m, roughening noise after each resampling
  double jitter_theta = 0.02;  // rad
  int min_updates = 5;        // do not declare convergence before this many scans
  double likelihood_scale = 0.01;  // tempering of the sensor model while global

  template <class V>
  void visit(V& v) {
    v("num_particles", num_particles, "particles spread over free space");
    v("converged_spread", converged_spread, "position spread below which it has converged (m)");
    v("converged_heading_spread", converged_heading_spread, "heading spread for convergence (rad)");
    v("sigma_scale", sigma_scale, "initial sensor sigma multiplier, annealed to 1");
    v("jitter_xy", jitter_xy, "position roughening per update (m)");
    v("jitter_theta", jitter_theta, "heading roughening per update (rad)");
    v("min_updates", min_updates, "least number of scans before convergence is declared");
    v("likelihood_scale", likelihood_scale, "factor on the log-likelihood while relocalizing");
  }
};

/// Correlative scan matching in full SLAM (ScanMatcher), on by default; measured on the simulator's
/// logs (the speed run, the maze explorer and logs/drive_maze*: 2-4x smaller pose error than the
/// filter on odometry alone) and on the CARMEN logs (Intel relation error 0.042 -> 0.019 m,
/// drifting-odometry logs 0.38 / 0.77 -> 0.14 / 0.13 m). `odometry`: the scan is matched against the map from the
/// odometry-predicted pose; a good match is the proposal: every particle is redrawn around the
/// matched pose with draw_sigma_xy / draw_sigma_theta, then weighted by the sensor model as usual.
/// No match (too little of the scan fits) falls back to the odometry action model. A degenerate
/// match (corridor) keeps odometry along its weak direction. `proposal`: in addition, each
/// particle's pose is refined by Gauss-Newton on the same likelihood grid, then jittered by
/// proposal_sigma_xy / proposal_sigma_theta (per-particle improved proposal; off, it measured worse).
struct ScanMatchParams {
  bool odometry = true;
  bool proposal = false;
  double window_xy = 0.3;         // m
  double window_theta = 0.35;     // rad
  double sigma = 0.05;            // m
  int levels = 4;
  double min_score = 0.3;
  int refine_iterations = 10;
  double min_information_ratio = 0.02;
  double jump_margin = 0.05;
  // The matcher's obstacles: log-odds above 9 (3 net hits) where the sensor model waits for 20.
  // A wall seen for the first time becomes an obstacle for the matcher within a few scans, so the
  // fringe of the map ahead (a wall seen at grazing angles, not yet an obstacle at 20) does not
  // pull every match back towards the mapped part: measured on a 41 m building, RMS 1.29 m with
  // 20, 0.11 m with 9; logs/drive_maze worst of 5 filter seeds 1.51 cm with 20, 1.06 cm with 9.
  int occupied_threshold = 9;
  double draw_sigma_xy = 0.002;     // m
  double draw_sigma_theta = 0.002;  // rad
  double proposal_sigma_xy = 0.01;
  double proposal_sigma_theta = 0.005;
  // Per update, a match moves the predicted position by at most max_correction_xy unless its
  // score beats the prediction's by free_correction_gain: a flat score landscape (a few far
  // walls, their range noise as wide as the likelihood) lets the match wander along it by
  // centimetres a scan, while a real error of the odometry (slip, a wheel spinning against a wall)
  // soon costs the prediction more than that and is corrected at once.
  // Measured on the 41 m building (filter seeds 1-4): RMS 8.7-23.7 cm without, 6.1-13.1 cm with;
  // logs/drive_maze unchanged (its largest correction is 1.4 cm).
  double max_correction_xy = 0.02;     // m (0 = any)
  double free_correction_gain = 0.05;  // mean likelihood (0..1)

  template <class V>
  void visit(V& v) {
    v("odometry", odometry, "full SLAM: draw the particles around the scan match of the odometry-predicted pose");
    v("proposal", proposal, "full SLAM: also refine each particle's predicted pose on the map (improved proposal)");
    v("window_xy", window_xy, "search half-width in x and y around the predicted pose (m)");
    v("window_theta", window_theta, "search half-width in heading (rad)");
    v("sigma", sigma, "width of the matcher's likelihood around obstacles (m)");
    v("levels", levels, "max-pooled resolution levels above the map's (coarsest 2^levels cells)");
    v("min_score", min_score, "least mean likelihood (0..1) of a usable match");
    v("refine_iterations", refine_iterations, "Gauss-Newton steps of the local refinement (0 = none)");
    v("min_information_ratio", min_information_ratio, "smallest/largest position information below which a match is degenerate");
    v("jump_margin", jump_margin, "score (0..1) by which the window's best must beat the refined prediction to be taken");
    v("occupied_threshold", occupied_threshold, "log-odds above which the matcher counts a cell as an obstacle (0..127)");
    v("draw_sigma_xy", draw_sigma_xy, "position std dev of the particles drawn around a match (m)");
    v("draw_sigma_theta", draw_sigma_theta, "heading std dev of the particles drawn around a match (rad)");
    v("proposal_sigma_xy", proposal_sigma_xy, "position jitter after the per-particle refinement (m)");
    v("proposal_sigma_theta", proposal_sigma_theta, "heading jitter after the per-particle refinement (rad)");
    v("max_correction_xy", max_correction_xy, "most a match may move the predicted position per update (m; 0 = any)");
    v("free_correction_gain", free_correction_gain, "score gain over the prediction (0..1) above which a match may move it any distance");
  }
};

/// Global consistency in full SLAM (ScanGraph): every scan the filter updates on is a node of a
/// pose graph. Consecutive nodes are tied by matching the scan against a submap of the nodes just
/// before it (not against the whole map, which already holds the loop's error once the robot is
/// back); every `loop_every` nodes the scan is matched against the submaps of older nodes within
/// `loop_search_radius` that are at least `loop_min_path` of travel behind. A good match is a loop
/// closure; Ceres then optimises the graph (Huber loss on the closures) and, when a node moved by
/// more than `rerender_shift`, the map is drawn anew from every scan at its optimised pose and the
/// particles follow the newest node.
struct PoseGraphParams {
  bool enabled = false;
  int chain_submap_nodes = 10;      // nodes before a scan whose points form its chain submap (3: csail worse)
  double chain_window_xy = 0.1;     // m
  double chain_window_theta = 0.05;  // rad
  double chain_sigma_xy = 0.01;     // m, standard deviation of a chain edge
  double chain_sigma_theta = 0.005;  // rad
  int loop_every = 5;               // nodes between loop-closure searches
  double loop_search_radius = 3.0;  // m
  double loop_min_path = 10.0;      // m of travel between the two nodes of a closure
  int loop_submap_nodes = 10;       // nodes on each side of the old node in its submap
  int loop_candidates = 2;          // old nodes tried per search (nearest first, far apart in the path)
  double loop_window_xy = 0.5;      // m
  double loop_window_theta = 0.15;  // rad
  double loop_min_score = 0.55;     // mean likelihood (0..1) of a closure
  double loop_sigma_xy = 0.03;      // m
  double loop_sigma_theta = 0.01;   // rad
  double huber_scale = 1.0;         // whitened residual beyond which a closure counts linearly
  double rerender_shift = 0.01;     // m; the map is drawn anew when a node moved more

  template <class V>
  void visit(V& v) {
    v("enabled", enabled, "full SLAM: pose graph with loop closure (scan graph)");
    v("chain_submap_nodes", chain_submap_nodes, "nodes before a scan that form its chain submap");
    v("chain_window_xy", chain_window_xy, "chain match search half-width (m)");
    v("chain_window_theta", chain_window_theta, "chain match search half-width in heading (rad)");
    v("chain_sigma_xy", chain_sigma_xy, "position std dev of a chain edge (m)");
    v("chain_sigma_theta", chain_sigma_theta, "heading std dev of a chain edge (rad)");
    v("loop_every", loop_every, "nodes between loop-closure searches");
    v("loop_search_radius", loop_search_radius, "old nodes this close are loop candidates (m)");
    v("loop_min_path", loop_min_path, "least travel between the nodes of a loop closure (m)");
    v("loop_submap_nodes", loop_submap_nodes, "nodes on each side of the old node in its submap");
    v("loop_candidates", loop_candidates, "old nodes tried per search");
    v("loop_window_xy", loop_window_xy, "loop match search half-width (m)");
    v("loop_window_theta", loop_window_theta, "loop match search half-width in heading (rad)");
    v("loop_min_score", loop_min_score, "least mean likelihood (0..1) of a loop closure");
    v("loop_sigma_xy", loop_sigma_xy, "position std dev of a loop edge (m)");
    v("loop_sigma_theta", loop_sigma_theta, "heading std dev of a loop edge (rad)");
    v("huber_scale", huber_scale, "whitened residual beyond which a loop edge counts linearly");
    v("rerender_shift", rerender_shift, "the map is drawn anew when optimisation moved a node more than this (m)");
  }
};

struct SlamParams {
  MappingParams mapping;
  ActionModelParams action;
  SensorModelParams sensor;
  ParticleFilterParams filter;
  RelocalizationParams relocalization;
  ScanMatchParams scan_match;
  PoseGraphParams pose_graph;
  double lidar_offset_x = 0.0;  // lidar frame in the robot frame (urdf: at the centre)
  double lidar_offset_y = 0.0;
  double lidar_offset_yaw = 0.0;
  double map_publish_period = 1.0;  // s
  double max_odometry_gap = 1.0;  // s; a scan with no odometry this close is skipped
  double max_clock_jump = 5.0;    // s; stamps farther from the stream's are outliers (StampGate)
  int clock_jump_confirmations = 3;  // that many agreeing far stamps are a new time base
  PlausibleLimits plausible;         // odometry and poses outside are rejected

  template <class V>
  void visit(V& v) {
    v.section("mapping", mapping);
    v.section("action", action);
    v.section("sensor", sensor);
    v.section("filter", filter);
    v.section("relocalization", relocalization);
    v.section("plausible", plausible);
    v.section("scan_match", scan_match);
    v.section("pose_graph", pose_graph);
    v("lidar_offset_x", lidar_offset_x, "lidar x in the robot frame (m)");
    v("lidar_offset_y", lidar_offset_y, "lidar y in the robot frame (m)");
    v("lidar_offset_yaw", lidar_offset_yaw, "lidar yaw in the robot frame (rad)");
    v("map_publish_period", map_publish_period, "seconds between SLAM_MAP messages");
    v("max_odometry_gap", max_odometry_gap, "largest gap between a scan and odometry (s)");
    v("max_clock_jump", max_clock_jump, "odometry, poses and scans stamped farther than this from the stream are rejected (s)");
    v("clock_jump_confirmations", clock_jump_confirmations, "this many agreeing far stamps in a row are a new time base (buffers reset)");
  }
};

/// Throws std::invalid_argument naming the first absurd value (negative sizes, zero cells,
/// odds outside 1..127, a stride below 1, ...).
void validate(const SlamParams& params);

}  // namespace botlab::slam
