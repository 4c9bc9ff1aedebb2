#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "competition/score.hpp"

using namespace botlab;
using namespace botlab::competition;

namespace {
// A trajectory along the points, `step` m apart, 0.1 s a sample, after standing still 1 s.
std::vector<StampedPose> drive(const std::vector<Point2>& pts, double step = 0.05) {
  std::vector<StampedPose> out;
  int64_t t = 0;
  for (int i = 0; i < 10; ++i, t += 100'000) out.push_back({t, Pose2D{pts[0].x, pts[0].y, 0.0}});
  for (size_t k = 1; k < pts.size(); ++k) {
    const double dx = pts[k].x - pts[k - 1].x, dy = pts[k].y - pts[k - 1].y;
    const int n = static_cast<int>(std::ceil(std::hypot(dx, dy) / step));
    for (int i = 1; i <= n; ++i, t += 100'000) {
      out.push_back({t, Pose2D{pts[k - 1].x + dx * i / n, pts[k - 1].y + dy * i / n, 0.0}});
    }
  }
  return out;
}
}  // namespace

TEST(CircuitLoops, CountsLoopsPassedInOrderAndTimesThem) {
  const std::vector<Point2> circuit = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  std::vector<Point2> two = circuit;
  two.insert(two.end(), circuit.begin() + 1, circuit.end());
  const CircuitResult r = circuit_loops(circuit, 2, drive(two));
  EXPECT_EQ(r.loops_done, 2);
  EXPECT_EQ(r.waypoints_passed, 8);
  ASSERT_EQ(r.loop_times_s.size(), 2u);
  EXPECT_NEAR(r.start_s, 1.0, 0.11);  // standing still does not count
  // 4 m a loop at 0.5 m/s, less the 0.15 m radius at each loop's end.
  EXPECT_NEAR(r.loop_times_s[0], 7.7, 0.3);
  EXPECT_NEAR(r.loop_times_s[1], 8.0, 0.3);
  EXPECT_NEAR(r.duration_s, r.loop_times_s[0] + r.loop_times_s[1], 1e-9);
  // Cutting a corner (skipping (1, 1)) does not finish the loop.
  const CircuitResult cut = circuit_loops(circuit, 1, drive({{0, 0}, {1, 0}, {0, 1}, {0, 0}}));
  EXPECT_EQ(cut.loops_done, 0);
  EXPECT_EQ(cut.waypoints_passed, 1);
  EXPECT_LT(cut.duration_s, 0.0);
  EXPECT_EQ(circuit_loops(circuit, 1, {}).loops_done, 0);
}

TEST(HomeError, DistanceAndWrappedHeading) {
  const HomeError e = home_error(Pose2D{0.03, 0.04, 3.1}, Pose2D{0.0, 0.0, -3.1});
  EXPECT_NEAR(e.distance_m, 0.05, 1e-12);
  EXPECT_NEAR(e.heading_deg, (2 * std::numbers::pi - 6.2) * 180.0 / std::numbers::pi, 1e-9);
}
