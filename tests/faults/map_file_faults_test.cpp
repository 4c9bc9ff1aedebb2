// .map loading refuses what is not a plain map file without hanging: devices (/dev/zero,
// /dev/urandom never end), FIFOs (opening one blocks until a writer comes), directories, and
// files whose header announces more (or far fewer) cells than the file can hold. Extreme but
// finite headers (a cell of 1e-300 m, an origin of 1e300) are refused too, and ray casting and
// clearance stay defined for far-away points.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/map_file.hpp"
#include "common/occupancy_grid.hpp"
#include "common/raycast.hpp"
#include "common/regular_file.hpp"
#include "planning/movingai.hpp"
#include "sim/world.hpp"

using namespace botlab;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  const fs::path dir = fs::temp_directory_path() / ("botlab_map_faults_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string write_file(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

std::string error_of(const std::string& path) {
  try {
    load_map_file(path);
  } catch (const MapFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MapFileFaults, DevicesAreRefusedNotRead) {
  for (const char* dev : {"/dev/zero", "/dev/urandom", "/dev/null"}) {
    const std::string e = error_of(dev);
    EXPECT_NE(e.find("not a regular file"), std::string::npos) << dev << ": " << e;
  }
  EXPECT_THROW(sim::load_world("/dev/zero.map"), sim::WorldError);  // does not exist
  EXPECT_THROW(planning::load_movingai_map("/dev/zero"), planning::MovingAiError);
  EXPECT_THROW(read_regular_file("/dev/urandom", 1 << 20), FileError);
}

TEST(MapFileFaults, FifoIsRefusedWithoutBlocking) {
  const fs::path fifo = temp_dir() / "fifo.map";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // With no writer, opening the FIFO for reading would block this test forever.
  const std::string e = error_of(fifo.string());
  EXPECT_NE(e.find("not a regular file"), std::string::npos) << e;
  EXPECT_THROW(planning::load_movingai_map(fifo.string()), planning::MovingAiError);
  fs::remove(fifo);
}

TEST(MapFileFaults, DirectoryIsRefused) {
  EXPECT_NE(error_of(temp_dir().string()).find("not a regular file"), std::string::npos);
}

TEST(MapFileFaults, HeaderAnnouncingMoreCellsThanTheFileHoldsIsRefusedBeforeReading) {
  // 10000 x 10000 cells announced, a few bytes present.
  const std::string path = write_file("short.map", "0 0 10000 10000 0.05\n0 0 0\n");
  const std::string e = error_of(path);
  EXPECT_NE(e.find("cannot fit"), std::string::npos) << e;
}

TEST(MapFileFaults, FileFarLargerThanItsHeaderIsRefused) {
  const std::string path = write_file("long.map", "0 0 1 1 0.05\n0" + std::string(200000, ' ') + "\n");
  EXPECT_NE(error_of(path).find("cannot fit"), std::string::npos);
}

TEST(MapFileFaults, GoodFilesStillLoad) {
  OccupancyGrid g(7, 3, 0.05, -1.0, 2.0, -5);
  g(6, 2) = 127;
  const std::string path = (temp_dir() / "good.map").string();
  save_map_file(path, g);
  const OccupancyGrid back = load_map_file(path);
  EXPECT_EQ(back.cells(), g.cells());
  EXPECT_EQ(back.width(), 7);
  // Windows line ends and a trailing blank line are still fine.
  const std::string crlf = write_file("crlf.map", "0 0 2 2 0.05\r\n1 2\r\n3 4\r\n\r\n");
  EXPECT_EQ(load_map_file(crlf).cells().size(), 4u);
}

TEST(MapHeaderRanges, ExtremeButFiniteHeadersAreRefused) {
  EXPECT_NE(error_of(write_file("tiny_cell.map", "0 0 1 1 1e-300\n0\n")).find("meters_per_cell"), std::string::npos);
  EXPECT_NE(error_of(write_file("huge_cell.map", "0 0 1 1 1e6\n0\n")).find("meters_per_cell"), std::string::npos);
  EXPECT_NE(error_of(write_file("far_origin.map", "1e300 0 1 1 0.05\n0\n")).find("beyond"), std::string::npos);
  EXPECT_NE(error_of(write_file("far_origin_y.map", "0 -1e300 1 1 0.05\n0\n")).find("beyond"), std::string::npos);
  EXPECT_NE(error_of(write_file("many.map", "0 0 2000000000 2000000000 0.05\n0\n")).find("larger"), std::string::npos);
  EXPECT_THROW(OccupancyGrid(1, 1, 1e-300, 0, 0), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(1, 1, 0.05, 1e300, 0), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(100000, 1000, 100.0, 0, 0), std::invalid_argument);  // reaches 1e7 m
  EXPECT_NO_THROW(OccupancyGrid(10, 10, 1e-4, -1e5, 1e5));
}

TEST(MapHeaderRanges, RaycastFromFarAwayStaysDefined) {
  OccupancyGrid g(20, 20, 0.05, 0.0, 0.0, -100);
  g(10, 10) = 100;
  for (double far : {1e30, -1e30, 1e300, -1e300, 3e9, -3e9}) {
    const RayHit h = cast_ray(g, far, 0.5, 0.0, 10.0, 0);
    EXPECT_FALSE(h.hit);
    EXPECT_EQ(h.range, 10.0);
    EXPECT_FALSE(cast_ray(g, 0.5, far, 1.0, 1e300, 0).hit);
  }
  // A huge max range from inside still finds the wall, and ends when it leaves the grid.
  const RayHit h = cast_ray(g, 0.0125, 0.5125, 0.0, 1e300, 0);
  EXPECT_TRUE(h.hit);
  EXPECT_NEAR(h.range, 0.5 - 0.0125, 1e-9);
  EXPECT_FALSE(cast_ray(g, 0.5125, 0.0125, 0.0, 1e300, 0).hit);
}

TEST(MapHeaderRanges, WorldClearanceAndCastFromFarAway) {
  OccupancyGrid g(20, 20, 0.05, -0.5, -0.5, -100);
  g(0, 0) = 100;
  const sim::World w = sim::World::from_grid(g);
  for (double far : {1e30, -1e30, 1e300}) {
    EXPECT_EQ(w.clearance(far, far, 1.0), 1.0);
    EXPECT_FALSE(w.cast(far, 0.0, 0.0, 5.0).has_value());
  }
  EXPECT_TRUE(std::isfinite(w.clearance(0.0, 0.0, 1e300)));
  EXPECT_NEAR(w.clearance(0.0, 0.0, 2.0), std::hypot(0.45, 0.45), 1e-9);
}
