#include <gtest/gtest.h>

#include <mbot_lcm_msgs/occupancy_grid_t.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

#include "common/map_file.hpp"

using namespace botlab;

TEST(Grid, WorldToCellUsesFloorFromTheOrigin) {
  OccupancyGrid g(10, 5, 0.5, -1.0, -2.0);
  EXPECT_EQ(g.world_to_cell(-1.0, -2.0), (Cell{0, 0}));
  EXPECT_EQ(g.world_to_cell(-0.51, -1.49), (Cell{0, 1}));
  EXPECT_EQ(g.world_to_cell(-1.01, -2.0), (Cell{-1, 0}));
  EXPECT_FALSE(g.in_bounds(g.world_to_cell(1e30, 0)));
  EXPECT_FALSE(g.in_bounds(g.world_to_cell(std::nan(""), 0)));
  const Point2 c = g.cell_center(1, 1);
  EXPECT_DOUBLE_EQ(c.x, -0.25);
  EXPECT_DOUBLE_EQ(c.y, -1.25);
}

TEST(Grid, RejectsAbsurdSizes) {
  EXPECT_THROW(OccupancyGrid(0, 5, 0.05, 0, 0), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(5, 5, 0.0, 0, 0), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(100000, 100000, 0.05, 0, 0), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(5, 5, 0.05, std::nan(""), 0), std::invalid_argument);
}

TEST(Grid, GrowToIncludeKeepsEveryCellAtItsWorldPlace) {
  OccupancyGrid g(4, 3, 0.5, -1.0, -1.0);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) g(x, y) = static_cast<int8_t>(10 * y + x);
  EXPECT_FALSE(g.grow_to_include(-1.0, -1.0, 0.9, 0.4, 2));  // already inside
  ASSERT_TRUE(g.grow_to_include(-1.7, -1.0, 3.2, 0.4, 2, OccupancyGrid::kMaxCells, -5));
  // Left: -1.7 is in cell -2, so 2 cells plus one; right: 3.2 is in cell 8, 5 cells beyond the
  // last (3), plus one; y unchanged.
  EXPECT_DOUBLE_EQ(g.origin_x(), -2.5);
  EXPECT_DOUBLE_EQ(g.origin_y(), -1.0);
  EXPECT_EQ(g.width(), 13);
  EXPECT_EQ(g.height(), 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) {
      const Point2 c{-1.0 + (x + 0.5) * 0.5, -1.0 + (y + 0.5) * 0.5};
      EXPECT_EQ(g.at(g.world_to_cell(c.x, c.y)), 10 * y + x);
    }
  EXPECT_EQ(g(0, 0), -5);
  EXPECT_EQ(g(12, 2), -5);
  // A small overhang still adds the step (here 3 cells at the bottom, where 2 would do).
  ASSERT_TRUE(g.grow_to_include(-2.0, -1.1, 0.0, 0.0, 3));
  EXPECT_DOUBLE_EQ(g.origin_y(), -2.5);
  EXPECT_EQ(g.height(), 6);
  EXPECT_EQ(g.at(g.world_to_cell(-0.75, -0.75)), 0 + 0);  // old cell (0, 0)
  EXPECT_EQ(g.at(g.world_to_cell(0.75, 0.25)), 10 * 2 + 3);
}

TEST(Grid, GrowToIncludeRefusesNonFiniteAndTooLarge) {
  OccupancyGrid g(4, 4, 0.5, 0.0, 0.0);
  EXPECT_FALSE(g.grow_to_include(std::nan(""), 0.0, 1.0, 1.0, 1));
  EXPECT_FALSE(g.grow_to_include(0.0, 0.0, std::numeric_limits<double>::infinity(), 1.0, 1));
  EXPECT_FALSE(g.grow_to_include(0.0, 0.0, 1e12, 1.0, 1));
  EXPECT_FALSE(g.grow_to_include(0.0, 0.0, 100.0, 100.0, 1, 1000));  // 200 x 200 cells > 1000
  EXPECT_FALSE(g.grow_to_include(0.0, 0.0, 3e5, 3e5, 1));  // beyond kMaxCells
  EXPECT_EQ(g.width(), 4);
  EXPECT_EQ(g.height(), 4);
  EXPECT_TRUE(g.grow_to_include(0.0, 0.0, 10.0, 1.0, 1, 1000));  // x = 10 is in cell 20: 22 x 4 cells
  EXPECT_EQ(g.width(), 22);
}

TEST(MapFile, TextRoundTrip) {
  OccupancyGrid g(3, 2, 0.05, -5.0, -7.5);
  g(0, 0) = -128;
  g(2, 0) = 127;
  g(1, 1) = 20;
  const OccupancyGrid back = parse_map_text(map_to_text(g));
  EXPECT_EQ(back.width(), 3);
  EXPECT_EQ(back.height(), 2);
  EXPECT_DOUBLE_EQ(back.origin_y(), -7.5);
  EXPECT_EQ(back.cells(), g.cells());
  // Row y = 0 comes first.
  EXPECT_EQ(map_to_text(g).substr(0, map_to_text(g).find('\n')), "-5 -7.5 3 2 0.05");
}

TEST(MapFile, LoadsTheCourseMaps) {
  const OccupancyGrid g = load_map_file(std::string(BOTLAB_DATA_DIR) + "/botlab_astar/maze.map");
  EXPECT_EQ(g.width(), 200);
  EXPECT_EQ(g.height(), 200);
  EXPECT_DOUBLE_EQ(g.meters_per_cell(), 0.05);
  EXPECT_DOUBLE_EQ(g.origin_x(), -5.0);
}

TEST(MapFile, FileRoundTrip) {
  OccupancyGrid g(4, 4, 0.025, -10, -10, -3);
  const auto path = (std::filesystem::temp_directory_path() / "botlab_map_roundtrip.map").string();
  save_map_file(path, g);
  EXPECT_EQ(load_map_file(path).cells(), g.cells());
}

TEST(MapFile, CorruptFilesGiveClearErrors) {
  auto error_of = [](const std::string& text) {
    try {
      parse_map_text(text, "bad.map");
    } catch (const MapFileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("").find("origin_x"), std::string::npos);
  EXPECT_NE(error_of("0 0 2 x 0.05\n").find("height"), std::string::npos);
  EXPECT_NE(error_of("0 0 -2 2 0.05\n").find("bad header"), std::string::npos);
  EXPECT_NE(error_of("0 0 2 2 0.05\n1 2 3\n").find("ends after 3 of 4"), std::string::npos);
  EXPECT_NE(error_of("0 0 2 1 0.05\n1 200\n").find("-128..127"), std::string::npos);
  EXPECT_NE(error_of("0 0 2 1 0.05\n1 2 3\n").find("unexpected data"), std::string::npos);
  EXPECT_NE(error_of("0 0 2 1 0.05\n1 a\n").find("line 2"), std::string::npos);
  EXPECT_NE(error_of("0 0 60000 60000 0.05\n").find("limit"), std::string::npos);
  EXPECT_THROW(load_map_file("/nonexistent.map"), MapFileError);
}

TEST(MapFile, LcmConversionChecksSizes) {
  OccupancyGrid g(3, 2, 0.05, 1, 2, 5);
  auto msg = to_lcm(g, 123);
  EXPECT_EQ(msg.num_cells, 6);
  EXPECT_EQ(from_lcm(msg).cells(), g.cells());
  msg.width = 4;
  EXPECT_THROW(from_lcm(msg), MapFileError);
  msg.width = 3;
  msg.meters_per_cell = -1;
  EXPECT_THROW(from_lcm(msg), MapFileError);
}
