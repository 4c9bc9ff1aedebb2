#include <gtest/gtest.h>

#include <random>

#include "viewer/map_tiles.hpp"

using namespace botlab::viewer;

namespace {
mbot_lcm_msgs::occupancy_grid_t grid(int w, int h, float origin = -1.0f) {
  mbot_lcm_msgs::occupancy_grid_t g{};
  g.utime = 42;
  g.width = w;
  g.height = h;
  g.origin_x = origin;
  g.origin_y = -2.0f;
  g.meters_per_cell = 0.05f;
  g.num_cells = w * h;
  g.cells.assign(static_cast<size_t>(w * h), 0);
  return g;
}
void set(mbot_lcm_msgs::occupancy_grid_t& g, int x, int y, int8_t v) { g.cells[static_cast<size_t>(y * g.width + x)] = v; }
}  // namespace

TEST(MapTiles, FirstMapIsAKeyframeOfTheKnownTilesOnly) {
  MapTiler tiler(16);
  auto g = grid(40, 20);  // 3 x 2 tiles, the right and top ones cut
  set(g, 0, 0, -100);
  set(g, 39, 19, 100);
  const auto change = tiler.update(g);
  ASSERT_TRUE(change);
  EXPECT_TRUE(change->keyframe);
  EXPECT_EQ(change->tiles, (std::vector<int>{0, 5}));
  EXPECT_EQ(tiler.tiles_x(), 3);
  EXPECT_EQ(tiler.tiles_y(), 2);
}

TEST(MapTiles, OnlyChangedTilesAreSentAndTheClientGridMatches) {
  MapTiler tiler(16);
  auto g = grid(40, 20);
  set(g, 3, 3, 50);
  ASSERT_TRUE(tiler.update(g));
  mbot_lcm_msgs::occupancy_grid_t client{};
  auto key = decode_tile_frame(tiler.encode_keyframe());
  ASSERT_TRUE(key);
  EXPECT_TRUE(key->keyframe);
  ASSERT_TRUE(apply_tile_frame(*key, client));
  EXPECT_EQ(client.cells, g.cells);
  EXPECT_FLOAT_EQ(client.origin_x, -1.0f);
  EXPECT_FLOAT_EQ(client.meters_per_cell, 0.05f);

  set(g, 20, 18, -60);  // tile (1, 1)
  set(g, 3, 3, 0);      // tile (0, 0) back to unknown: must still be sent
  const auto change = tiler.update(g);
  ASSERT_TRUE(change);
  EXPECT_FALSE(change->keyframe);
  EXPECT_EQ(change->tiles, (std::vector<int>{0, 4}));
  const std::string frame = tiler.encode(change->tiles, false);
  const auto diff = decode_tile_frame(frame);
  ASSERT_TRUE(diff);
  EXPECT_EQ(diff->tiles.size(), 2u);
  EXPECT_EQ(diff->sequence, 2u);
  ASSERT_TRUE(apply_tile_frame(*diff, client));
  EXPECT_EQ(client.cells, g.cells);

  const auto same = tiler.update(g);
  ASSERT_TRUE(same);
  EXPECT_TRUE(same->tiles.empty());
}

TEST(MapTiles, GeometryChangeIsAKeyframe) {
  MapTiler tiler(16);
  ASSERT_TRUE(tiler.update(grid(20, 20)));
  const auto moved = tiler.update(grid(20, 20, 5.0f));
  ASSERT_TRUE(moved);
  EXPECT_TRUE(moved->keyframe);
  mbot_lcm_msgs::occupancy_grid_t client = grid(10, 10);
  const auto diff = decode_tile_frame(tiler.encode({0}, false));
  ASSERT_TRUE(diff);
  EXPECT_FALSE(apply_tile_frame(*diff, client));  // a diff for another geometry is refused
}

TEST(MapTiles, MalformedGridsAreRefused) {
  MapTiler tiler;
  auto bad = grid(10, 10);
  bad.cells.resize(99);
  EXPECT_FALSE(tiler.update(bad));
  auto zero = grid(10, 10);
  zero.meters_per_cell = 0;
  EXPECT_FALSE(tiler.update(zero));
  EXPECT_FALSE(tiler.update(grid(0, 10)));
  EXPECT_FALSE(tiler.has_map());
  EXPECT_TRUE(tiler.encode_keyframe().empty());
}

TEST(MapTiles, CompressesATypicalMapWell) {
  MapTiler tiler(32);
  auto g = grid(400, 400);
  for (int x = 50; x < 350; ++x) {
    set(g, x, 50, 127);
    set(g, x, 349, 127);
    for (int y = 51; y < 349; ++y) set(g, x, y, -127);
  }
  ASSERT_TRUE(tiler.update(g));
  const std::string key = tiler.encode_keyframe();
  EXPECT_LT(key.size(), g.cells.size() / 50) << "keyframe of a 160000-cell map: " << key.size() << " bytes";
}

TEST(MapTiles, CorruptFramesDoNotDecode) {
  MapTiler tiler(8);
  auto g = grid(16, 16);
  std::mt19937 rng(3);
  for (auto& c : g.cells) c = static_cast<int8_t>(rng() % 255 - 127);
  ASSERT_TRUE(tiler.update(g));
  const std::string frame = tiler.encode_keyframe();
  ASSERT_TRUE(decode_tile_frame(frame));
  EXPECT_FALSE(decode_tile_frame(frame.substr(0, 30)));
  EXPECT_FALSE(decode_tile_frame(frame.substr(0, frame.size() - 1)));
  std::string bad_magic = frame;
  bad_magic[0] = 'X';
  EXPECT_FALSE(decode_tile_frame(bad_magic));
  std::string bad_z = frame;
  bad_z[kTileFrameHeaderBytes + 5] ^= 0x55;
  EXPECT_FALSE(decode_tile_frame(bad_z));
  EXPECT_FALSE(zlib_decompress(zlib_compress(std::string(1000, 'a')), 999));  // over the limit
}
