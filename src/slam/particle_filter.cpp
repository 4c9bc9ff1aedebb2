#include "slam/particle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace botlab::slam {

ParticleFilter::ParticleFilter(const ParticleFilterParams& params)
    : params_(params), rng_(static_cast<uint64_t>(params.seed)) {}

void ParticleFilter::initialize_at(const Pose2D& pose, int num_particles) {
  const int n = std::max(1, num_particles);
  particles_.assign(static_cast<size_t>(n), Particle{pose, pose, 1.0 / n});
}

bool ParticleFilter::draw_free(const OccupancyGrid& map, Pose2D& out) {
  // Rejection sampling over the whole grid (the report regenerates particles until they are in
  // free space); bounded so that an almost-full map cannot loop forever.
  for (int tries = 0; tries < 100000; ++tries) {
    const int x = static_cast<int>(rng_.below(static_cast<uint64_t>(map.width())));
    const int y = static_cast<int>(rng_.below(static_cast<uint64_t>(map.height())));
    if (map(x, y) >= 0) continue;
    out.x = map.origin_x() + (x + rng_.uniform()) * map.meters_per_cell();
    out.y = map.origin_y() + (y + rng_.uniform()) * map.meters_per_cell();
    out.theta = wrap_angle((rng_.uniform() * 2.0 - 1.0) * std::numbers::pi);
    return true;
  }
  return false;
}

bool ParticleFilter::initialize_uniform(const OccupancyGrid& map, int num_particles) {
  if (map.empty() || std::none_of(map.cells().begin(), map.cells().end(), [](int8_t v) { return v < 0; })) {
    return false;
  }
  const int n = std::max(1, num_particles);
  std::vector<Particle> fresh(static_cast<size_t>(n));
  for (Particle& p : fresh) {
    if (!draw_free(map, p.pose)) {
      // Very sparse free space: fall back to an explicit list of free cells.
      std::vector<size_t> free_cells;
      for (size_t i = 0; i < map.cells().size(); ++i) {
        if (map.cells()[i] < 0) free_cells.push_back(i);
      }
      const size_t c = free_cells[static_cast<size_t>(rng_.below(free_cells.size()))];
      const int x = static_cast<int>(c % static_cast<size_t>(map.width()));
      const int y = static_cast<int>(c / static_cast<size_t>(map.width()));
      p.pose = {map.origin_x() + (x + rng_.uniform()) * map.meters_per_cell(),
                map.origin_y() + (y + rng_.uniform()) * map.meters_per_cell(), (rng_.uniform() * 2 - 1) * std::numbers::pi};
    }
    p.parent = p.pose;
    p.weight = 1.0 / n;
  }
  particles_ = std::move(fresh);
  return true;
}

void ParticleFilter::resample(int count) {
  const int n_in = size();
  if (n_in == 0) return;
  const int n = count > 0 ? count : n_in;
  scratch_.resize(static_cast<size_t>(n));
  // Alg. 2 (low-variance sampling).
  double total = 0.0;
  for (const Particle& p : particles_) total += p.weight;
  if (!(total > 0.0) || !std::isfinite(total)) {
    for (Particle& p : particles_) p.weight = 1.0;
    total = n_in;
  }
  const double step = total / n;
  const double r = rng_.uniform(0.0, step);
  int idx = 0;
  double s = particles_[0].weight;
  for (int i = 0; i < n; ++i) {
    const double u = r + i * step;
    while (u > s && idx < n_in - 1) {
      ++idx;
      s += particles_[static_cast<size_t>(idx)].weight;
    }
    Particle& out = scratch_[static_cast<size_t>(i)];
    out = particles_[static_cast<size_t>(idx)];
    out.weight = 1.0 / n;
  }
  particles_.swap(scratch_);
}

void ParticleFilter::predict(const ActionModel& action) {
  for (Particle& p : particles_) {
    p.parent = p.pose;
    p.pose = action.sample(p.pose, rng_);
  }
}

void ParticleFilter::draw_around(const Pose2D& pose, double sigma_xy, double sigma_theta) {
  for (Particle& p : particles_) {
    p.parent = p.pose;
    p.pose = pose;
  }
  jitter(sigma_xy, sigma_theta);
  uniform_weights();
}

void ParticleFilter::jitter(double sigma_xy, double sigma_theta) {
  for (Particle& p : particles_) {
    p.pose.x += sigma_xy * rng_.normal();
    p.pose.y += sigma_xy * rng_.normal();
    p.pose.theta = wrap_angle(p.pose.theta + sigma_theta * rng_.normal());
  }
}

void ParticleFilter::weight(const SensorModel& sensor, double sigma_scale, bool accumulate) {
  const size_t n = particles_.size();
  log_w_.resize(n);
  double best = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    double l = sensor.log_likelihood(particles_[i].pose, sigma_scale);
    if (accumulate) l += particles_[i].weight > 0.0 ? std::log(particles_[i].weight) : -std::numeric_limits<double>::infinity();
    log_w_[i] = std::isfinite(l) ? l : -std::numeric_limits<double>::infinity();
    best = std::max(best, log_w_[i]);
  }
  if (!std::isfinite(best)) {
    uniform_weights();
    return;
  }
  double total = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double w = std::exp(log_w_[i] - best);
    particles_[i].weight = w;
    total += w;
  }
  for (Particle& p : particles_) p.weight /= total;
}

void ParticleFilter::uniform_weights() {
  const double w = particles_.empty() ? 0.0 : 1.0 / static_cast<double>(particles_.size());
  for (Particle& p : particles_) p.weight = w;
}

Pose2D ParticleFilter::estimate() const {
  if (particles_.empty()) return {};
  const auto best = std::max_element(particles_.begin(), particles_.end(),
                                     [](const Particle& a, const Particle& b) { return a.weight < b.weight; });
  const double r2 = params_.estimate_radius * params_.estimate_radius;
  double sw = 0.0, sx = 0.0, sy = 0.0, sc = 0.0, ss = 0.0;
  for (const Particle& p : particles_) {
    const double dx = p.pose.x - best->pose.x, dy = p.pose.y - best->pose.y;
    if (dx * dx + dy * dy > r2) continue;
    sw += p.weight;
    sx += p.weight * p.pose.x;
    sy += p.weight * p.pose.y;
    sc += p.weight * std::cos(p.pose.theta);
    ss += p.weight * std::sin(p.pose.theta);
  }
  if (!(sw > 0.0)) return best->pose;
  return {sx / sw, sy / sw, std::atan2(ss, sc)};
}

Spread ParticleFilter::spread() const {
  Spread out;
  double sw = 0.0, sx = 0.0, sy = 0.0, sc = 0.0, ss = 0.0;
  for (const Particle& p : particles_) {
    sw += p.weight;
    sx += p.weight * p.pose.x;
    sy += p.weight * p.pose.y;
    sc += p.weight * std::cos(p.pose.theta);
    ss += p.weight * std::sin(p.pose.theta);
  }
  if (!(sw > 0.0)) return out;
  const double mx = sx / sw, my = sy / sw;
  double var = 0.0;
  for (const Particle& p : particles_) {
    var += p.weight * ((p.pose.x - mx) * (p.pose.x - mx) + (p.pose.y - my) * (p.pose.y - my));
  }
  out.position = std::sqrt(std::max(0.0, var / sw));
  const double resultant = std::clamp(std::hypot(sc, ss) / sw, 1e-12, 1.0);
  out.heading = std::sqrt(std::max(0.0, -2.0 * std::log(resultant)));
  return out;
}

double ParticleFilter::quality(const SensorModel& sensor) const {
  return sensor.fit_fraction(estimate(), params_.quality_hit_distance);
}

int ParticleFilter::reinvigorate(const OccupancyGrid& map, double fraction) {
  const int n = size();
  const int k = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * n));
  if (k <= 0 || map.empty()) return 0;
  int replaced = 0;
  for (int j = 0; j < k; ++j) {
    Particle& p = particles_[static_cast<size_t>((static_cast<int64_t>(j) * n) / k)];
    Pose2D pose;
    if (!draw_free(map, pose)) break;
    p.pose = p.parent = pose;
    ++replaced;
  }
  double total = 0.0;
  for (Particle& p : particles_) total += p.weight;
  if (total > 0.0) {
    for (Particle& p : particles_) p.weight /= total;
  }
  return replaced;
}

double ParticleFilter::effective_sample_size() const {
  double s = 0.0;
  for (const Particle& p : particles_) s += p.weight * p.weight;
  return s > 0.0 ? 1.0 / s : 0.0;
}

}  // namespace botlab::slam
