#pragma once
// Projection of a point onto a line segment: the nearest point of the segment and the distance to
// it. The simulator's vector worlds, the drive-square figures and the exploration path check use
// this one definition.
#include <algorithm>
#include <cmath>

#include "common/occupancy_grid.hpp"

namespace botlab {

struct SegmentProjection {
  double t = 0.0;  // position along the segment, 0 at a, 1 at b (clamped to [0, 1])
  Point2 point;    // the segment's point nearest to p: a + t (b - a)
  double distance = 0.0;
};

/// Projects p onto the segment [a, b]. A degenerate segment (a == b) projects everything onto a.
inline SegmentProjection project_onto_segment(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  SegmentProjection out;
  out.t = t;
  out.point = {a.x + t * dx, a.y + t * dy};
  out.distance = std::hypot(out.point.x - p.x, out.point.y - p.y);
  return out;
}

/// Distance from p to the nearest point of the segment [a, b].
inline double point_segment_distance(const Point2& p, const Point2& a, const Point2& b) {
  return project_onto_segment(p, a, b).distance;
}

}  // namespace botlab
