#pragma once
// Monte Carlo localization (report §II.C.2.a): low-variance resampling (Alg. 2) of the posterior
// into the prior, the action model for the proposal, the sensor model for the new weights
// (normalised from log-likelihoods), and a pose estimate.
//
// Quality measure (drives reinvigoration, report §II.C.3): the share of the scan's rays that,
// cast from the estimated pose, end within `quality_hit_distance` of an obstacle of the map
// (SensorModel::fit_fraction). It is 1 when the estimate explains the scan, near 0 when the
// filter has lost the robot. Below `quality_threshold` (0.15) a `reinvigorate_fraction` of the
// particles is replaced by particles drawn uniformly over the map's free cells.
//
// All random draws come from one botlab::Rng (common/random.hpp) seeded from the parameters, so a
// replay is deterministic, with every standard library. Buffers are allocated once per particle count, never per update.
#include <cstdint>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/random.hpp"
#include "slam/action_model.hpp"
#include "slam/sensor_model.hpp"
#include "slam/slam_params.hpp"

namespace botlab::slam {

struct Particle {
  Pose2D pose;
  Pose2D parent;
  double weight = 0.0;
};

/// Weighted spread of a particle set: position std dev (m) and circular heading std dev (rad).
struct Spread {
  double position = 0.0;
  double heading = 0.0;
};

class ParticleFilter {
 public:
  explicit ParticleFilter(const ParticleFilterParams& params);

  /// All particles at `pose` with equal weights.
  void initialize_at(const Pose2D& pose, int num_particles);
  /// Particles uniform over the free cells (log-odds < 0) of `map`, uniform heading: each draw is
  /// a random cell of the whole grid, redrawn until it is free. Returns false (and leaves the
  /// filter unchanged) if the map has no free cell.
  bool initialize_uniform(const OccupancyGrid& map, int num_particles);

  /// Alg. 2 on the current weights into `count` particles (count = size() when 0).
  void resample(int count = 0);
  /// Moves every particle by the action model's last delta (eqs. 24-29).
  void predict(const ActionModel& action);
  /// Applies `f` to every particle's pose (e.g. a scan-matching refinement).
  template <class F>
  void refine_each(F&& f) {
    for (Particle& p : particles_) f(p.pose);
  }
  /// Adds zero-mean Gaussian noise to every particle (roughening for global localization).
  void jitter(double sigma_xy, double sigma_theta);
  /// Proposal from a scan match: every particle is redrawn from N(pose, diag(sigma_xy^2,
  /// sigma_xy^2, sigma_theta^2)), its current pose becoming its parent; weights become uniform.
  void draw_around(const Pose2D& pose, double sigma_xy, double sigma_theta);
  /// New weights from the sensor model's prepared scan, normalised (log-sum-exp). With
  /// `accumulate` the old weights are kept as a prior (used when resampling was skipped).
  void weight(const SensorModel& sensor, double sigma_scale = 1.0, bool accumulate = false);
  /// Sets all weights equal (action-only mode).
  void uniform_weights();

  /// Weighted mean of the particles within estimate_radius of the best one (circular mean for
  /// the heading).
  Pose2D estimate() const;
  Spread spread() const;
  /// The quality measure above, for the current estimate.
  double quality(const SensorModel& sensor) const;
  /// Replaces a fraction of the particles (spread evenly over the set) by free-space draws.
  int reinvigorate(const OccupancyGrid& map, double fraction);

  /// Effective sample size 1 / sum(w^2) of the normalised weights.
  double effective_sample_size() const;

  const std::vector<Particle>& particles() const { return particles_; }
  int size() const { return static_cast<int>(particles_.size()); }
  Rng& rng() { return rng_; }

 private:
  bool draw_free(const OccupancyGrid& map, Pose2D& out);
  ParticleFilterParams params_;
  Rng rng_;
  std::vector<Particle> particles_;
  std::vector<Particle> scratch_;
  std::vector<double> log_w_;
};

}  // namespace botlab::slam
