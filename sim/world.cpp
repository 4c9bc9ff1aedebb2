#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "common/grid_image.hpp"
#include "common/map_file.hpp"
#include "common/raycast.hpp"
#include "common/segment.hpp"
#include "common/random.hpp"

namespace botlab::sim {

namespace {

// Distance along the ray (origin o, unit direction d) to segment s, or +inf if it misses.
double ray_segment(double ox, double oy, double dx, double dy, const Segment& s) {
  const double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y;
  const double denom = dx * ey - dy * ex;  // cross(d, e)
  const double wx = s.a.x - ox, wy = s.a.y - oy;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (std::abs(denom) < 1e-15) {
    return kInf;  // parallel (collinear rays graze the wall: no return, as a real lidar)
  }
  const double t = (wx * ey - wy * ex) / denom;  // along the ray
  const double u = (wx * dy - wy * dx) / denom;  // along the segment
  if (t < 0.0 || u < 0.0 || u > 1.0) {
    return kInf;
  }
  return t;
}

}  // namespace

World World::from_grid(OccupancyGrid grid, int occupied_above) {
  if (grid.empty()) {
    throw WorldError("grid world is empty");
  }
  World w;
  w.is_grid_ = true;
  w.grid_ = std::move(grid);
  w.occupied_above_ = occupied_above;
  return w;
}

World World::from_segments(std::vector<Segment> segments) {
  if (segments.empty()) {
    throw WorldError("vector world has no walls");
  }
  World w;
  w.is_grid_ = false;
  w.segments_ = std::move(segments);
  return w;
}

std::optional<double> World::cast(double x, double y, double angle, double max_range) const {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(angle) || !(max_range > 0.0)) {
    return std::nullopt;
  }
  if (is_grid_) {
    const RayHit hit = cast_ray(grid_, x, y, angle, max_range, occupied_above_);
    if (hit.hit && hit.range <= max_range) {
      return hit.range;
    }
    return std::nullopt;
  }
  const double dx = std::cos(angle), dy = std::sin(angle);
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments_) {
    best = std::min(best, ray_segment(x, y, dx, dy, s));
  }
  if (best <= max_range) {
    return best;
  }
  return std::nullopt;
}

double World::clearance(double x, double y, double cap) const {
  double best = cap;
  if (!is_grid_) {
    for (const Segment& s : segments_) {
      best = std::min(best, point_segment_distance({x, y}, s.a, s.b));
    }
    return best;
  }
  const double mpc = grid_.meters_per_cell();
  // The square of cells within cap, clipped to the grid (in 64 bits: a far point or a huge cap
  // must not overflow the indices).
  const double reach = std::min(std::ceil(cap / mpc) + 1.0, 4.0e9);
  if (!(reach >= 0.0)) return best;
  const auto r = static_cast<int64_t>(reach);
  const Cell c = grid_.world_to_cell(x, y);
  const int64_t j0 = std::max<int64_t>(0, c.y - r), j1 = std::min<int64_t>(grid_.height() - 1, c.y + r);
  const int64_t i0 = std::max<int64_t>(0, c.x - r), i1 = std::min<int64_t>(grid_.width() - 1, c.x + r);
  for (int64_t jj = j0; jj <= j1; ++jj) {
    for (int64_t ii = i0; ii <= i1; ++ii) {
      const int i = static_cast<int>(ii), j = static_cast<int>(jj);
      if (grid_(i, j) <= occupied_above_) continue;
      // Distance from the point to the cell square.
      const double x0 = grid_.origin_x() + i * mpc, y0 = grid_.origin_y() + j * mpc;
      const double ddx = std::max({x0 - x, 0.0, x - (x0 + mpc)});
      const double ddy = std::max({y0 - y, 0.0, y - (y0 + mpc)});
      best = std::min(best, std::sqrt(ddx * ddx + ddy * ddy));
    }
  }
  return best;
}

Bounds World::bounds() const {
  if (is_grid_) {
    return {grid_.origin_x(), grid_.origin_y(), grid_.origin_x() + grid_.width() * grid_.meters_per_cell(),
            grid_.origin_y() + grid_.height() * grid_.meters_per_cell()};
  }
  Bounds b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Segment& s : segments_) {
    for (const Point2& p : {s.a, s.b}) {
      b.min_x = std::min(b.min_x, p.x);
      b.min_y = std::min(b.min_y, p.y);
      b.max_x = std::max(b.max_x, p.x);
      b.max_y = std::max(b.max_y, p.y);
    }
  }
  return b;
}

OccupancyGrid World::ground_truth(double meters_per_cell, double margin) const {
  if (is_grid_) {
    OccupancyGrid out = grid_;
    for (int8_t& v : out.cells()) {
      v = v > occupied_above_ ? int8_t{127} : int8_t{-127};
    }
    return out;
  }
  const Bounds b = bounds();
  const double ox = std::floor((b.min_x - margin) / meters_per_cell) * meters_per_cell;
  const double oy = std::floor((b.min_y - margin) / meters_per_cell) * meters_per_cell;
  const int w = static_cast<int>(std::ceil((b.max_x + margin - ox) / meters_per_cell));
  const int h = static_cast<int>(std::ceil((b.max_y + margin - oy) / meters_per_cell));
  OccupancyGrid grid(w, h, meters_per_cell, ox, oy, -127);
  for (const Segment& s : segments_) {
    const double len = std::hypot(s.b.x - s.a.x, s.b.y - s.a.y);
    const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.25 * meters_per_cell))));
    for (int k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      const Cell c = grid.world_to_cell(s.a.x + t * (s.b.x - s.a.x), s.a.y + t * (s.b.y - s.a.y));
      if (grid.in_bounds(c)) grid(c.x, c.y) = 127;
    }
  }
  return grid;
}

World load_world(const std::string& path) {
  const bool is_map = path.size() >= 4 && path.compare(path.size() - 4, 4, ".map") == 0;
  if (is_map) {
    try {
      return World::from_grid(load_map_file(path));
    } catch (const MapFileError& e) {
      throw WorldError(e.what());
    }
  }
  std::ifstream in(path);
  if (!in) {
    throw WorldError("cannot open world file '" + path + "'");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_world_text(ss.str(), path);
}

double parse_world_number(const std::string& tok, const std::string& where) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(tok, &used);
  } catch (const std::exception&) {
    throw WorldError(where + "'" + tok + "' is not a number");
  }
  if (used != tok.size()) throw WorldError(where + "'" + tok + "' is not a number");
  if (!std::isfinite(v)) throw WorldError(where + "'" + tok + "' is not finite");
  return v;
}

namespace {

std::vector<double> parse_numbers(std::istringstream& in, const std::string& where) {
  std::vector<double> out;
  for (std::string tok; in >> tok;) out.push_back(parse_world_number(tok, where));
  return out;
}

}  // namespace

World parse_world_text(const std::string& text, const std::string& source_name) {
  std::vector<Segment> segs;
  std::istringstream lines(text);
  std::string line;
  int lineno = 0;
  while (std::getline(lines, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream in(line);
    std::string keyword;
    if (!(in >> keyword)) continue;
    if (keyword == "cone" || keyword == "block") continue;  // camera objects: sim/scene_objects.hpp
    const std::string where = source_name + ":" + std::to_string(lineno) + ": ";
    const std::vector<double> v = parse_numbers(in, where);
    if (keyword == "wall") {
      if (v.size() != 4) throw WorldError(where + "wall needs 4 numbers (x1 y1 x2 y2), got " + std::to_string(v.size()));
      Segment s{{v[0], v[1]}, {v[2], v[3]}};
      if (std::hypot(v[2] - v[0], v[3] - v[1]) < 1e-9) throw WorldError(where + "wall has zero length");
      segs.push_back(s);
    } else if (keyword == "box") {
      if (v.size() != 4 && v.size() != 5)
        throw WorldError(where + "box needs 4 or 5 numbers (cx cy width height [yaw_deg]), got " + std::to_string(v.size()));
      if (!(v[2] > 0.0) || !(v[3] > 0.0)) throw WorldError(where + "box width and height must be positive");
      const double yaw = v.size() == 5 ? v[4] * std::numbers::pi / 180.0 : 0.0;
      const double c = std::cos(yaw), s = std::sin(yaw);
      const double hx = 0.5 * v[2], hy = 0.5 * v[3];
      Point2 corners[4];
      const double lx[4] = {-hx, hx, hx, -hx}, ly[4] = {-hy, -hy, hy, hy};
      for (int k = 0; k < 4; ++k) corners[k] = {v[0] + c * lx[k] - s * ly[k], v[1] + s * lx[k] + c * ly[k]};
      for (int k = 0; k < 4; ++k) segs.push_back({corners[k], corners[(k + 1) % 4]});
    } else if (keyword == "polygon") {
      if (v.size() < 6 || v.size() % 2 != 0)
        throw WorldError(where + "polygon needs an even count of at least 6 numbers (x y per vertex), got " +
                         std::to_string(v.size()));
      const size_t n = v.size() / 2;
      for (size_t k = 0; k < n; ++k) {
        const size_t m = (k + 1) % n;
        Segment s{{v[2 * k], v[2 * k + 1]}, {v[2 * m], v[2 * m + 1]}};
        if (std::hypot(s.b.x - s.a.x, s.b.y - s.a.y) < 1e-9) throw WorldError(where + "polygon has repeated vertices");
        segs.push_back(s);
      }
    } else {
      throw WorldError(where + "unknown statement '" + keyword + "' (expected wall, box, polygon, cone or block)");
    }
  }
  if (segs.empty()) {
    throw WorldError(source_name + ": no walls (expected wall, box or polygon lines)");
  }
  return World::from_segments(std::move(segs));
}

std::string world_to_text(const World& world) {
  std::ostringstream out;
  out.precision(9);
  out << "# botlab vector world: wall x1 y1 x2 y2 (metres)\n";
  for (const Segment& s : world.segments()) {
    out << "wall " << s.a.x << ' ' << s.a.y << ' ' << s.b.x << ' ' << s.b.y << '\n';
  }
  return out.str();
}

void save_ground_truth(const World& world, const std::string& stem, double meters_per_cell) {
  const OccupancyGrid grid = world.ground_truth(meters_per_cell);
  try {
    save_map_file(stem + ".map", grid);
  } catch (const MapFileError& e) {
    throw WorldError(e.what());
  }
  viz::GridImage image(grid, 3);
  image.save(stem + ".png");
}

std::optional<Pose2D> random_free_pose(const World& world, double clearance, uint64_t seed, Point2 from) {
  constexpr double kStep = 0.05;
  const Bounds b = world.bounds();
  const int w = static_cast<int>(std::ceil((b.max_x - b.min_x) / kStep)) + 1;
  const int h = static_cast<int>(std::ceil((b.max_y - b.min_y) / kStep)) + 1;
  const auto at = [&](int x, int y) { return Point2{b.min_x + x * kStep, b.min_y + y * kStep}; };
  const auto roomy = [&](Point2 p) { return world.clearance(p.x, p.y, clearance) >= clearance; };
  const int sx = static_cast<int>(std::lround((from.x - b.min_x) / kStep));
  const int sy = static_cast<int>(std::lround((from.y - b.min_y) / kStep));
  if (sx < 0 || sy < 0 || sx >= w || sy >= h || !roomy(at(sx, sy))) return std::nullopt;
  // Flood the lattice from `from` through positions with room.
  std::vector<uint8_t> seen(static_cast<size_t>(w) * h, 0);
  std::vector<int> reachable{sy * w + sx};
  seen[reachable[0]] = 1;
  for (size_t k = 0; k < reachable.size(); ++k) {
    const int x = reachable[k] % w, y = reachable[k] / w;
    constexpr int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};
    for (int d = 0; d < 4; ++d) {
      const int nx = x + kDx[d], ny = y + kDy[d];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h || seen[ny * w + nx]) continue;
      seen[ny * w + nx] = 1;
      if (roomy(at(nx, ny))) reachable.push_back(ny * w + nx);
    }
  }
  Rng rng(seed);
  const int cell = reachable[rng.below(reachable.size())];
  const Point2 p = at(cell % w, cell / w);
  return Pose2D{p.x, p.y, rng.uniform(-std::numbers::pi, std::numbers::pi)};
}

}  // namespace botlab::sim
