#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "common/map_file.hpp"
#include "sim/maze.hpp"
#include "sim/world.hpp"

using namespace botlab;
using namespace botlab::sim;

namespace {

// Expected range from (px, py) inside the axis-aligned room [-h, h]^2 along angle a.
double room_range(double px, double py, double a, double h) {
  const double c = std::cos(a), s = std::sin(a);
  double t = INFINITY;
  if (c > 1e-12) t = std::min(t, (h - px) / c);
  if (c < -1e-12) t = std::min(t, (-h - px) / c);
  if (s > 1e-12) t = std::min(t, (h - py) / s);
  if (s < -1e-12) t = std::min(t, (-h - py) / s);
  return t;
}

std::string expect_error(const std::string& text) {
  try {
    parse_world_text(text, "test.world");
  } catch (const WorldError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(World, VectorRoomCastMatchesGeometry) {
  const World w = parse_world_text("# a 4 m room\nbox 0 0 4 4\n");
  ASSERT_EQ(w.segments().size(), 4u);
  for (int k = 0; k < 360; ++k) {
    const double a = k * std::numbers::pi / 180.0 + 0.001;
    const auto r = w.cast(0.3, -0.7, a, 12.0);
    ASSERT_TRUE(r.has_value());
    EXPECT_NEAR(*r, room_range(0.3, -0.7, a, 2.0), 1e-9) << "angle " << a;
  }
  EXPECT_FALSE(w.cast(0.0, 0.0, 0.0, 1.5).has_value()) << "wall at 2 m is beyond max range 1.5 m";
  EXPECT_NEAR(w.clearance(1.5, 0.0, 10.0), 0.5, 1e-12);
}

TEST(World, RotatedBoxAndPolygon) {
  const World w = parse_world_text("box 0 0 2 2 45\npolygon 5 5 6 5 6 6\n");
  EXPECT_EQ(w.segments().size(), 7u);
  // A square of side 2 turned by 45°: a vertex at (sqrt2, 0).
  const auto r = w.cast(0.0, 0.0, 0.0, 12.0);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(*r, std::sqrt(2.0), 1e-9);
  const auto r2 = w.cast(0.0, 0.0, std::numbers::pi / 4, 12.0);
  ASSERT_TRUE(r2.has_value());
  EXPECT_NEAR(*r2, 1.0, 1e-9);
}

TEST(World, MalformedFilesNameTheLine) {
  EXPECT_NE(expect_error("wall 0 0 1 1\nwall 0 0 1\n").find("test.world:2:"), std::string::npos);
  EXPECT_NE(expect_error("box 0 0 1 x\n").find("'x' is not a number"), std::string::npos);
  EXPECT_NE(expect_error("\n\nfloor 1 2 3 4\n").find("test.world:3: unknown statement 'floor'"), std::string::npos);
  EXPECT_NE(expect_error("wall 1 1 1 1\n").find("zero length"), std::string::npos);
  EXPECT_NE(expect_error("wall 0 0 nan 1\n").find("not finite"), std::string::npos);
  EXPECT_NE(expect_error("polygon 0 0 1 1\n").find("polygon needs"), std::string::npos);
  EXPECT_NE(expect_error("box 0 0 -1 1\n").find("positive"), std::string::npos);
  EXPECT_NE(expect_error("# only a comment\n").find("no walls"), std::string::npos);
  EXPECT_NE(expect_error("wall 0 0 1 1 2\n").find("test.world:1: wall needs 4 numbers"), std::string::npos);
}

TEST(World, LoadErrorsAreWorldErrors) {
  EXPECT_THROW(load_world("/nonexistent/file.world"), WorldError);
  const auto dir = std::filesystem::temp_directory_path();
  const std::string bad_map = (dir / "botlab_sim_bad.map").string();
  {
    std::ofstream(bad_map) << "0 0 2 2 0.05\n1 2 3\n";
  }
  try {
    load_world(bad_map);
    FAIL() << "truncated map accepted";
  } catch (const WorldError& e) {
    EXPECT_NE(std::string(e.what()).find("botlab_sim_bad.map"), std::string::npos) << e.what();
  }
}

TEST(World, GridWorldCastsToCellBoundaries) {
  // 100 x 100 cells of 5 cm from (-2.5, -2.5); walls in columns/rows 9 and 90 => inner faces at +-2 m.
  OccupancyGrid g(100, 100, 0.05, -2.5, -2.5, -127);
  for (int i = 0; i < 100; ++i) {
    g(9, i) = g(90, i) = g(i, 9) = g(i, 90) = 127;
  }
  const World w = World::from_grid(g);
  for (int k = 0; k < 72; ++k) {
    const double a = k * 5.0 * std::numbers::pi / 180.0 + 0.01;
    const auto r = w.cast(0.3, -0.7, a, 12.0);
    ASSERT_TRUE(r.has_value());
    EXPECT_NEAR(*r, room_range(0.3, -0.7, a, 2.0), 1e-9);
  }
  EXPECT_NEAR(w.clearance(1.5, 0.0, 10.0), 0.5, 1e-9);
}

TEST(World, SharedArenasAreWorlds) {
  for (const char* name : {"convex_10mx10m_5cm", "drive_square_10mx10m_5cm", "obstacle_slam_10mx10m_5cm"}) {
    const World w = load_world(std::string(BOTLAB_DATA_DIR) + "/botlab_maps/" + name + ".map");
    ASSERT_TRUE(w.is_grid());
    // From the arena centre every direction meets a wall within a few metres.
    for (int k = 0; k < 36; ++k) {
      const auto r = w.cast(0.0, 0.0, k * std::numbers::pi / 18.0, 12.0);
      ASSERT_TRUE(r.has_value()) << name << " ray " << k;
      EXPECT_GT(*r, 0.3) << name;
      EXPECT_LT(*r, 5.0) << name;
    }
  }
}

TEST(World, GroundTruthOfVectorWorld) {
  const World w = parse_world_text("box 0 0 4 4\n");
  const OccupancyGrid g = w.ground_truth(0.05, 0.5);
  EXPECT_NEAR(g.origin_x(), -2.5, 1e-9);
  EXPECT_EQ(g.width(), 100);
  const Cell wall = g.world_to_cell(2.0 - 1e-6, 0.3);
  const Cell free = g.world_to_cell(0.0, 0.0);
  EXPECT_TRUE(g.at(wall) == 127 || g.at({wall.x + 1, wall.y}) == 127);
  EXPECT_EQ(g.at(free), -127);
  const auto dir = std::filesystem::temp_directory_path() / "botlab_sim_gt";
  save_ground_truth(w, dir.string());
  const OccupancyGrid back = load_map_file(dir.string() + ".map");
  EXPECT_EQ(back.cells(), g.cells());
  EXPECT_TRUE(std::filesystem::exists(dir.string() + ".png"));
  // The text form round-trips.
  const World again = parse_world_text(world_to_text(w));
  EXPECT_EQ(again.segments().size(), w.segments().size());
}

TEST(Maze, EveryTileReachableAndCircuitClear) {
  for (int64_t seed = 1; seed <= 20; ++seed) {
    MazeParams p;
    p.seed = seed;
    p.columns = 3 + static_cast<int>(seed % 5);
    p.rows = 2 + static_cast<int>(seed % 4);
    const Maze m = Maze::generate(p);
    for (int r = 0; r < m.rows(); ++r) {
      for (int c = 0; c < m.columns(); ++c) {
        EXPECT_FALSE(m.shortest_path({0, 0}, {c, r}).empty()) << "seed " << seed << " tile " << c << "," << r;
      }
    }
    // The circuit's legs between tile centres keep well clear of every wall and post.
    const auto circuit = m.circuit();
    ASSERT_GE(circuit.size(), 2u);
    EXPECT_NEAR(circuit.front().x, 0.0, 1e-12);
    EXPECT_NEAR(circuit.back().y, 0.0, 1e-12);
    for (size_t i = 0; i + 1 < circuit.size(); ++i) {
      EXPECT_NEAR(std::hypot(circuit[i + 1].x - circuit[i].x, circuit[i + 1].y - circuit[i].y), p.tile_size, 1e-9);
      for (int k = 0; k <= 10; ++k) {
        const double t = k / 10.0;
        const double x = circuit[i].x + t * (circuit[i + 1].x - circuit[i].x);
        const double y = circuit[i].y + t * (circuit[i + 1].y - circuit[i].y);
        EXPECT_GT(m.world().clearance(x, y, 1.0), 0.2) << "seed " << seed;
      }
    }
  }
}

TEST(Maze, SeedDeterminesTheMaze) {
  MazeParams p;
  const Maze a = Maze::generate(p), b = Maze::generate(p);
  EXPECT_EQ(world_to_text(a.world()), world_to_text(b.world()));
  p.seed = 2;
  EXPECT_NE(world_to_text(Maze::generate(p).world()), world_to_text(a.world()));
  p.columns = 0;
  EXPECT_THROW(Maze::generate(p), WorldError);
}

TEST(World, SquareArenaSuitsDriveSquare) {
  // The README's live recipe: drive_square (1 m, counter-clockwise from (0, 0) facing +x) in
  // sim/worlds/square_arena.world keeps well clear of every wall.
  const World w = load_world(std::string(BOTLAB_REPO_DIR) + "/sim/worlds/square_arena.world");
  const std::vector<std::pair<double, double>> corners = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  double nearest = 10.0;
  for (size_t k = 1; k < corners.size(); ++k) {
    for (int i = 0; i <= 100; ++i) {
      const double t = i / 100.0;
      const double x = corners[k - 1].first + t * (corners[k].first - corners[k - 1].first);
      const double y = corners[k - 1].second + t * (corners[k].second - corners[k - 1].second);
      nearest = std::min(nearest, w.clearance(x, y, 10.0));
    }
  }
  EXPECT_GT(nearest, 0.5);
  EXPECT_LT(nearest, 1.0);  // and the walls are in lidar view
}
