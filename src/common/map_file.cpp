#include "common/map_file.hpp"

#include <mbot_lcm_msgs/occupancy_grid_t.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/regular_file.hpp"

namespace botlab {
namespace {

// A minimal tokenizer over the whole text that knows which line it is on, for error messages.
class Tokens {
 public:
  explicit Tokens(const std::string& text) : text_(text) {}
  bool next(std::string_view& tok) {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= text_.size()) return false;
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    tok = std::string_view(text_).substr(start, pos_ - start);
    return true;
  }
  int line() const { return line_; }

 private:
  const std::string& text_;
  size_t pos_ = 0;
  int line_ = 1;
};

template <class T>
bool parse_number(std::string_view tok, T& out) {
  auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return ec == std::errc() && ptr == tok.data() + tok.size();
}

struct MapHeader {
  double origin_x = 0, origin_y = 0, mpc = 0;
  int width = 0, height = 0;
};

MapHeader read_header(Tokens& tokens, const std::string& source) {
  std::string_view tok;
  auto header_value = [&](const char* what, auto& out) {
    if (!tokens.next(tok)) throw MapFileError(source + ": header ends before " + what);
    if (!parse_number(tok, out)) {
      throw MapFileError(source + ": line " + std::to_string(tokens.line()) + ": " + what + " '" +
                         std::string(tok) + "' is not a number");
    }
  };
  MapHeader h;
  header_value("origin_x", h.origin_x);
  header_value("origin_y", h.origin_y);
  header_value("width", h.width);
  header_value("height", h.height);
  header_value("meters_per_cell", h.mpc);
  return h;
}

OccupancyGrid make_grid(const MapHeader& h, const std::string& source) {
  try {
    return OccupancyGrid(h.width, h.height, h.mpc, h.origin_x, h.origin_y);
  } catch (const std::invalid_argument& e) {
    throw MapFileError(source + ": bad header: " + e.what());
  }
}

}  // namespace

OccupancyGrid parse_map_text(const std::string& text, const std::string& source) {
  Tokens tokens(text);
  std::string_view tok;
  OccupancyGrid grid = make_grid(read_header(tokens, source), source);
  auto& cells = grid.cells();
  for (size_t i = 0; i < cells.size(); ++i) {
    if (!tokens.next(tok)) {
      throw MapFileError(source + ": ends after " + std::to_string(i) + " of " + std::to_string(cells.size()) +
                         " cells");
    }
    int v = 0;
    if (!parse_number(tok, v) || v < -128 || v > 127) {
      throw MapFileError(source + ": line " + std::to_string(tokens.line()) + ": cell value '" + std::string(tok) +
                         "' is not an integer in -128..127");
    }
    cells[i] = static_cast<int8_t>(v);
  }
  if (tokens.next(tok)) {
    throw MapFileError(source + ": line " + std::to_string(tokens.line()) + ": unexpected data after " +
                       std::to_string(cells.size()) + " cells");
  }
  return grid;
}

OccupancyGrid load_map_file(const std::string& path) {
  try {
    const RegularFile file(path);  // refuses devices and FIFOs without blocking
    // The header first: the cells it announces must fit the file's size before the rest is read.
    // Each cell takes at least 2 bytes (a digit and a separator, the last one may lack it), at
    // most kMaxBytesPerCell (e.g. "-128\r\n" and some slack).
    constexpr int64_t kMaxHeaderBytes = 512, kMaxBytesPerCell = 8, kSlackBytes = 65536;
    const std::string head = file.read(0, static_cast<std::size_t>(std::min(file.size(), kMaxHeaderBytes)));
    Tokens tokens(head);
    const MapHeader h = read_header(tokens, path);
    try {
      OccupancyGrid::validate(h.width, h.height, h.mpc, h.origin_x, h.origin_y);
    } catch (const std::invalid_argument& e) {
      throw MapFileError(path + ": bad header: " + e.what());
    }
    const int64_t cells = static_cast<int64_t>(h.width) * static_cast<int64_t>(h.height);
    const int64_t min_bytes = 2 * cells - 1, max_bytes = kMaxHeaderBytes + kMaxBytesPerCell * cells + kSlackBytes;
    if (file.size() < min_bytes || file.size() > max_bytes) {
      throw MapFileError(path + ": the header announces " + std::to_string(h.width) + " x " +
                         std::to_string(h.height) + " cells, which cannot fit in the file's " +
                         std::to_string(file.size()) + " bytes");
    }
    return parse_map_text(file.read(0, static_cast<std::size_t>(file.size())), path);
  } catch (const FileError& e) {
    throw MapFileError(std::string(e.what()) + " (map file)");
  }
}

std::string map_to_text(const OccupancyGrid& grid) {
  std::string out;
  out.reserve(static_cast<size_t>(grid.num_cells()) * 3 + 64);
  std::ostringstream header;
  header.precision(9);
  header << grid.origin_x() << ' ' << grid.origin_y() << ' ' << grid.width() << ' ' << grid.height() << ' '
         << grid.meters_per_cell() << '\n';
  out += header.str();
  char buf[8];
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, static_cast<int>(grid(x, y)));
      (void)ec;
      out.append(buf, ptr);
      out.push_back(x + 1 < grid.width() ? ' ' : '\n');
    }
  }
  return out;
}

void save_map_file(const std::string& path, const OccupancyGrid& grid) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw MapFileError(path + ": cannot create map file");
  out << map_to_text(grid);
  if (!out) throw MapFileError(path + ": write failed");
}

mbot_lcm_msgs::occupancy_grid_t to_lcm(const OccupancyGrid& grid, int64_t utime) {
  mbot_lcm_msgs::occupancy_grid_t msg;
  msg.utime = utime;
  msg.origin_x = static_cast<float>(grid.origin_x());
  msg.origin_y = static_cast<float>(grid.origin_y());
  msg.meters_per_cell = static_cast<float>(grid.meters_per_cell());
  msg.width = grid.width();
  msg.height = grid.height();
  msg.num_cells = static_cast<int32_t>(grid.num_cells());
  msg.cells = grid.cells();
  return msg;
}

OccupancyGrid from_lcm(const mbot_lcm_msgs::occupancy_grid_t& msg) {
  if (static_cast<int64_t>(msg.width) * msg.height != msg.num_cells ||
      static_cast<int64_t>(msg.cells.size()) != msg.num_cells) {
    throw MapFileError("occupancy_grid_t: " + std::to_string(msg.width) + " x " + std::to_string(msg.height) +
                       " does not match num_cells " + std::to_string(msg.num_cells));
  }
  try {
    OccupancyGrid grid(msg.width, msg.height, msg.meters_per_cell, msg.origin_x, msg.origin_y);
    grid.cells() = msg.cells;
    return grid;
  } catch (const std::invalid_argument& e) {
    throw MapFileError(std::string("occupancy_grid_t: ") + e.what());
  }
}

}  // namespace botlab
