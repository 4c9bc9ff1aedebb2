#pragma once
// The SLAM map sent incrementally: the grid is cut into square tiles, and each new map sends only
// the tiles that changed since the previous one, zlib-compressed, in one binary frame.
//
// Frame (little-endian): 52-byte header, then a zlib stream.
//   0 u32 magic 0x31544D42 ("BMT1")   4 u32 sequence      8 u32 flags (1 = keyframe)
//  12 i32 width   16 i32 height        20 f32 origin_x    24 f32 origin_y   28 f32 meters_per_cell
//  32 u32 tile_size  36 u32 num_tiles  40 f64 utime       48 u32 compressed bytes
// Inflated: per tile u16 tx, u16 ty, then its cells (int8 log-odds), row by row (x fastest); edge
// tiles are cut to the grid. A keyframe starts a new grid of all-unknown (0) cells and carries
// only tiles with some known cell; a diff frame carries every tile that changed.
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace botlab::viewer {

inline constexpr uint32_t kTileFrameMagic = 0x31544D42;
inline constexpr size_t kTileFrameHeaderBytes = 52;

struct TileChange {
  bool keyframe = false;    // geometry changed (or first map): clients must start over
  std::vector<int> tiles;   // tile indices (ty * tiles_x + tx) that differ from the previous map
};

class MapTiler {
 public:
  explicit MapTiler(int tile_size = 32);

  /// Takes the next map. Returns nullopt (and keeps the previous map) if the grid is malformed
  /// (non-positive size, cells not width*height, cell size not positive).
  std::optional<TileChange> update(const mbot_lcm_msgs::occupancy_grid_t& grid);

  bool has_map() const { return width_ > 0; }
  /// A frame with the given tiles of the current map.
  std::string encode(const std::vector<int>& tiles, bool keyframe) const;
  /// A keyframe of the current map (what a new client needs); empty string if there is no map.
  std::string encode_keyframe() const;

  int tiles_x() const { return tiles_x_; }
  int tiles_y() const { return tiles_y_; }
  int tile_size() const { return tile_size_; }
  uint32_t sequence() const { return sequence_; }

 private:
  bool tile_differs(const std::vector<int8_t>& cells, int tile) const;
  bool tile_known(int tile) const;

  int tile_size_;
  int width_ = 0, height_ = 0, tiles_x_ = 0, tiles_y_ = 0;
  float origin_x_ = 0, origin_y_ = 0, meters_per_cell_ = 0;
  int64_t utime_ = 0;
  uint32_t sequence_ = 0;
  std::vector<int8_t> cells_;
};

/// A decoded frame (for tests and tools; the page decodes frames in JavaScript).
struct TileFrame {
  uint32_t sequence = 0;
  bool keyframe = false;
  int width = 0, height = 0, tile_size = 0;
  float origin_x = 0, origin_y = 0, meters_per_cell = 0;
  double utime = 0;
  struct Tile {
    int tx = 0, ty = 0;
    std::vector<int8_t> cells;
  };
  std::vector<Tile> tiles;
};
std::optional<TileFrame> decode_tile_frame(std::string_view frame);

/// Applies a frame to a grid a client keeps (resets it on a keyframe). False if the frame does
/// not fit the grid (a diff for another geometry).
bool apply_tile_frame(const TileFrame& frame, mbot_lcm_msgs::occupancy_grid_t& grid);

/// zlib (RFC 1950) compression, as the browser's DecompressionStream("deflate") reads it.
std::string zlib_compress(std::string_view data);
std::optional<std::string> zlib_decompress(std::string_view data, size_t max_bytes);

}  // namespace botlab::viewer
