#include "viewer/map_tiles.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstring>

namespace botlab::viewer {

namespace {
template <class T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));  // hosts are little-endian (x86-64, arm64): the frame's order
  out.append(b, sizeof(T));
}
template <class T>
T get(std::string_view in, size_t at) {
  T v;
  std::memcpy(&v, in.data() + at, sizeof(T));
  return v;
}
}  // namespace

MapTiler::MapTiler(int tile_size) : tile_size_(std::clamp(tile_size, 4, 1024)) {}

bool MapTiler::tile_differs(const std::vector<int8_t>& cells, int tile) const {
  const int tx = tile % tiles_x_, ty = tile / tiles_x_;
  const int x0 = tx * tile_size_, y0 = ty * tile_size_;
  const int x1 = std::min(width_, x0 + tile_size_), y1 = std::min(height_, y0 + tile_size_);
  for (int y = y0; y < y1; ++y) {
    const size_t row = static_cast<size_t>(y) * static_cast<size_t>(width_);
    if (std::memcmp(cells.data() + row + x0, cells_.data() + row + x0, static_cast<size_t>(x1 - x0)) != 0) return true;
  }
  return false;
}

bool MapTiler::tile_known(int tile) const {
  const int tx = tile % tiles_x_, ty = tile / tiles_x_;
  const int x0 = tx * tile_size_, y0 = ty * tile_size_;
  const int x1 = std::min(width_, x0 + tile_size_), y1 = std::min(height_, y0 + tile_size_);
  for (int y = y0; y < y1; ++y) {
    const auto* row = cells_.data() + static_cast<size_t>(y) * static_cast<size_t>(width_);
    for (int x = x0; x < x1; ++x) {
      if (row[x] != 0) return true;
    }
  }
  return false;
}

std::optional<TileChange> MapTiler::update(const mbot_lcm_msgs::occupancy_grid_t& grid) {
  if (grid.width <= 0 || grid.height <= 0 || grid.width > 65535 * 4 || grid.height > 65535 * 4 ||
      static_cast<int64_t>(grid.cells.size()) != int64_t{grid.width} * grid.height || !(grid.meters_per_cell > 0.0f)) {
    return std::nullopt;
  }
  TileChange change;
  change.keyframe = grid.width != width_ || grid.height != height_ || grid.origin_x != origin_x_ ||
                    grid.origin_y != origin_y_ || grid.meters_per_cell != meters_per_cell_;
  if (change.keyframe) {
    width_ = grid.width;
    height_ = grid.height;
    origin_x_ = grid.origin_x;
    origin_y_ = grid.origin_y;
    meters_per_cell_ = grid.meters_per_cell;
    tiles_x_ = (width_ + tile_size_ - 1) / tile_size_;
    tiles_y_ = (height_ + tile_size_ - 1) / tile_size_;
    cells_ = grid.cells;
    for (int t = 0; t < tiles_x_ * tiles_y_; ++t) {
      if (tile_known(t)) change.tiles.push_back(t);
    }
  } else {
    for (int t = 0; t < tiles_x_ * tiles_y_; ++t) {
      if (tile_differs(grid.cells, t)) change.tiles.push_back(t);
    }
    cells_ = grid.cells;
  }
  utime_ = grid.utime;
  ++sequence_;
  return change;
}

std::string MapTiler::encode(const std::vector<int>& tiles, bool keyframe) const {
  std::string raw;
  for (const int t : tiles) {
    if (t < 0 || t >= tiles_x_ * tiles_y_) continue;
    const int tx = t % tiles_x_, ty = t / tiles_x_;
    put<uint16_t>(raw, static_cast<uint16_t>(tx));
    put<uint16_t>(raw, static_cast<uint16_t>(ty));
    const int x0 = tx * tile_size_, y0 = ty * tile_size_;
    const int x1 = std::min(width_, x0 + tile_size_), y1 = std::min(height_, y0 + tile_size_);
    for (int y = y0; y < y1; ++y) {
      const auto* row = cells_.data() + static_cast<size_t>(y) * static_cast<size_t>(width_);
      raw.append(reinterpret_cast<const char*>(row + x0), static_cast<size_t>(x1 - x0));
    }
  }
  const std::string z = zlib_compress(raw);
  std::string out;
  out.reserve(kTileFrameHeaderBytes + z.size());
  put<uint32_t>(out, kTileFrameMagic);
  put<uint32_t>(out, sequence_);
  put<uint32_t>(out, keyframe ? 1u : 0u);
  put<int32_t>(out, width_);
  put<int32_t>(out, height_);
  put<float>(out, origin_x_);
  put<float>(out, origin_y_);
  put<float>(out, meters_per_cell_);
  put<uint32_t>(out, static_cast<uint32_t>(tile_size_));
  put<uint32_t>(out, static_cast<uint32_t>(tiles.size()));
  put<double>(out, static_cast<double>(utime_));
  put<uint32_t>(out, static_cast<uint32_t>(z.size()));
  out += z;
  return out;
}

std::string MapTiler::encode_keyframe() const {
  if (!has_map()) return {};
  std::vector<int> tiles;
  for (int t = 0; t < tiles_x_ * tiles_y_; ++t) {
    if (tile_known(t)) tiles.push_back(t);
  }
  return encode(tiles, true);
}

std::optional<TileFrame> decode_tile_frame(std::string_view frame) {
  if (frame.size() < kTileFrameHeaderBytes || get<uint32_t>(frame, 0) != kTileFrameMagic) return std::nullopt;
  TileFrame f;
  f.sequence = get<uint32_t>(frame, 4);
  f.keyframe = (get<uint32_t>(frame, 8) & 1u) != 0;
  f.width = get<int32_t>(frame, 12);
  f.height = get<int32_t>(frame, 16);
  f.origin_x = get<float>(frame, 20);
  f.origin_y = get<float>(frame, 24);
  f.meters_per_cell = get<float>(frame, 28);
  f.tile_size = static_cast<int>(get<uint32_t>(frame, 32));
  const uint32_t num_tiles = get<uint32_t>(frame, 36);
  f.utime = get<double>(frame, 40);
  const uint32_t zbytes = get<uint32_t>(frame, 48);
  if (f.width <= 0 || f.height <= 0 || f.tile_size <= 0 || frame.size() != kTileFrameHeaderBytes + zbytes) {
    return std::nullopt;
  }
  const size_t max_raw = static_cast<size_t>(num_tiles) * (4 + static_cast<size_t>(f.tile_size) * f.tile_size);
  const auto raw = zlib_decompress(frame.substr(kTileFrameHeaderBytes), max_raw);
  if (!raw) return std::nullopt;
  const int tiles_x = (f.width + f.tile_size - 1) / f.tile_size, tiles_y = (f.height + f.tile_size - 1) / f.tile_size;
  size_t at = 0;
  for (uint32_t i = 0; i < num_tiles; ++i) {
    if (at + 4 > raw->size()) return std::nullopt;
    TileFrame::Tile tile;
    tile.tx = get<uint16_t>(*raw, at);
    tile.ty = get<uint16_t>(*raw, at + 2);
    at += 4;
    if (tile.tx >= tiles_x || tile.ty >= tiles_y) return std::nullopt;
    const int w = std::min(f.tile_size, f.width - tile.tx * f.tile_size);
    const int h = std::min(f.tile_size, f.height - tile.ty * f.tile_size);
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    if (at + n > raw->size()) return std::nullopt;
    tile.cells.assign(reinterpret_cast<const int8_t*>(raw->data() + at), reinterpret_cast<const int8_t*>(raw->data() + at + n));
    at += n;
    f.tiles.push_back(std::move(tile));
  }
  if (at != raw->size()) return std::nullopt;
  return f;
}

bool apply_tile_frame(const TileFrame& frame, mbot_lcm_msgs::occupancy_grid_t& grid) {
  if (frame.keyframe) {
    grid.width = frame.width;
    grid.height = frame.height;
    grid.origin_x = frame.origin_x;
    grid.origin_y = frame.origin_y;
    grid.meters_per_cell = frame.meters_per_cell;
    grid.num_cells = frame.width * frame.height;
    grid.cells.assign(static_cast<size_t>(grid.num_cells), 0);
  } else if (grid.width != frame.width || grid.height != frame.height ||
             static_cast<int64_t>(grid.cells.size()) != int64_t{grid.width} * grid.height) {
    return false;
  }
  grid.utime = static_cast<int64_t>(frame.utime);
  for (const auto& tile : frame.tiles) {
    const int x0 = tile.tx * frame.tile_size, y0 = tile.ty * frame.tile_size;
    const int w = std::min(frame.tile_size, frame.width - x0);
    for (size_t i = 0; i < tile.cells.size(); ++i) {
      const int x = x0 + static_cast<int>(i) % w, y = y0 + static_cast<int>(i) / w;
      grid.cells[static_cast<size_t>(y) * static_cast<size_t>(grid.width) + static_cast<size_t>(x)] = tile.cells[i];
    }
  }
  return true;
}

std::string zlib_compress(std::string_view data) {
  uLongf bound = compressBound(static_cast<uLong>(data.size()));
  std::string out(bound, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &bound, reinterpret_cast<const Bytef*>(data.data()),
                static_cast<uLong>(data.size()), 6) != Z_OK) {
    return {};
  }
  out.resize(bound);
  return out;
}

std::optional<std::string> zlib_decompress(std::string_view data, size_t max_bytes) {
  z_stream zs{};
  if (inflateInit(&zs) != Z_OK) return std::nullopt;
  std::string out;
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  zs.avail_in = static_cast<uInt>(data.size());
  char buf[16384];
  int rc = Z_OK;
  while (rc == Z_OK) {
    zs.next_out = reinterpret_cast<Bytef*>(buf);
    zs.avail_out = sizeof(buf);
    rc = inflate(&zs, Z_NO_FLUSH);
    if (rc != Z_OK && rc != Z_STREAM_END) break;
    out.append(buf, sizeof(buf) - zs.avail_out);
    if (out.size() > max_bytes) {
      rc = Z_DATA_ERROR;
      break;
    }
    if (rc == Z_OK && zs.avail_in == 0 && zs.avail_out != 0) {
      rc = Z_DATA_ERROR;  // truncated stream
      break;
    }
  }
  inflateEnd(&zs);
  if (rc != Z_STREAM_END) return std::nullopt;
  return out;
}

}  // namespace botlab::viewer
