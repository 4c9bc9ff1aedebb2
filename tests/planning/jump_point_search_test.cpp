// Jump point search must find exactly A*'s optimal length (Moving AI rules) on every query:
// random grids of several densities, mazes of corridors, and the edge cases.
#include <gtest/gtest.h>

#include <cmath>

#include "common/random.hpp"
#include "planning/jump_point_search.hpp"
#include "planning/movingai.hpp"

using namespace botlab::planning;
using botlab::Rng;

namespace {

MovingAiMap random_map(Rng& rng, int w, int h, double p_blocked) {
  MovingAiMap m;
  m.width = w;
  m.height = h;
  m.passable.resize(static_cast<size_t>(w) * h);
  for (auto& c : m.passable) c = rng.bernoulli(p_blocked) ? 0 : 1;
  return m;
}

// Rooms and corridors: horizontal and vertical walls with random doors.
MovingAiMap rooms_map(Rng& rng, int w, int h) {
  MovingAiMap m;
  m.width = w;
  m.height = h;
  m.passable.assign(static_cast<size_t>(w) * h, 1);
  const auto door = [](Rng& r) { return static_cast<int>(r.below(10)); };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool wall = (x % 10 == 5 && door(rng) != 0) || (y % 8 == 4 && door(rng) > 1);
      if (wall) m.passable[static_cast<size_t>(y) * w + x] = 0;
    }
  }
  return m;
}

int compare_on(const MovingAiMap& map, Rng& rng, int queries) {
  MovingAiSolver astar(map);
  JumpPointSearch jps;
  jps.set_grid(map.width, map.height, map.passable);
  const auto ux = [&](Rng& r) { return static_cast<int>(r.below(static_cast<uint64_t>(map.width))); };
  const auto uy = [&](Rng& r) { return static_cast<int>(r.below(static_cast<uint64_t>(map.height))); };
  int found = 0;
  for (int q = 0; q < queries; ++q) {
    const int sx = ux(rng), sy = uy(rng), gx = ux(rng), gy = uy(rng);
    const MovingAiSolution a = astar.solve(sx, sy, gx, gy);
    const JumpPointResult j = jps.search(sx, sy, gx, gy);
    EXPECT_EQ(a.found, j.found) << "(" << sx << "," << sy << ") -> (" << gx << "," << gy << ")";
    if (a.found && j.found) {
      EXPECT_NEAR(j.length, a.length, 1e-9 * std::max(1.0, a.length))
          << "(" << sx << "," << sy << ") -> (" << gx << "," << gy << ")";
      ++found;
    }
  }
  return found;
}

}  // namespace

TEST(JumpPointSearch, SameLengthAsAStarOnRandomGrids) {
  Rng rng(7);
  int found = 0;
  for (const double p : {0.0, 0.1, 0.2, 0.3, 0.4}) {
    for (int k = 0; k < 4; ++k) {
      const MovingAiMap map = random_map(rng, 20 + 13 * k, 15 + 11 * k, p);
      found += compare_on(map, rng, 150);
    }
  }
  EXPECT_GT(found, 1000);  // most queries had a path: lengths were really compared
}

TEST(JumpPointSearch, SameLengthAsAStarInRoomsAndCorridors) {
  Rng rng(11);
  int found = 0;
  for (int k = 0; k < 5; ++k) found += compare_on(rooms_map(rng, 64 + 10 * k, 48 + 8 * k), rng, 200);
  EXPECT_GT(found, 500);
}

TEST(JumpPointSearch, ExpandsFewerNodesThanAStarInOpenSpace) {
  MovingAiMap map;
  map.width = map.height = 200;
  map.passable.assign(200 * 200, 1);
  for (int y = 20; y < 180; ++y) map.passable[static_cast<size_t>(y) * 200 + 100] = 0;  // one long wall
  JumpPointSearch jps;
  jps.set_grid(map.width, map.height, map.passable);
  MovingAiSolver astar(map);
  const JumpPointResult j = jps.search(10, 100, 190, 100);
  const MovingAiSolution a = astar.solve(10, 100, 190, 100);
  ASSERT_TRUE(j.found);
  EXPECT_NEAR(j.length, a.length, 1e-9);
  EXPECT_LT(j.expansions * 20, a.expansions);
}

TEST(JumpPointSearch, EdgeCases) {
  MovingAiMap map;
  map.width = 4;
  map.height = 3;
  map.passable = {1, 1, 0, 1,  //
                  1, 0, 0, 1,  //
                  1, 1, 0, 1};
  JumpPointSearch jps;
  jps.set_grid(map.width, map.height, map.passable);
  EXPECT_TRUE(jps.search(0, 0, 0, 0).found);
  EXPECT_EQ(jps.search(0, 0, 0, 0).length, 0.0);
  EXPECT_FALSE(jps.search(0, 0, 3, 0).found);   // a wall splits the map
  EXPECT_FALSE(jps.search(0, 0, 2, 0).found);   // goal blocked
  EXPECT_FALSE(jps.search(-1, 0, 0, 0).found);  // start outside
  EXPECT_FALSE(jps.search(0, 0, 4, 0).found);   // goal outside
  const JumpPointResult r = jps.search(1, 0, 1, 2);  // around the block at (1,1): no corner cutting
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.length, 4.0, 1e-12);
}
