#pragma once
// The .map file format (docs/protocol.md §5) and conversion to and from occupancy_grid_t.
// Header "origin_x origin_y width height meters_per_cell", then height rows of width int8
// log-odds values, row y = 0 first, x fastest.
#include <stdexcept>
#include <string>

#include "common/occupancy_grid.hpp"

namespace mbot_lcm_msgs {
class occupancy_grid_t;
}

namespace botlab {

class MapFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws MapFileError naming the file and the problem (bad header, value out of -128..127,
/// too few or too many cells, not a number).
OccupancyGrid load_map_file(const std::string& path);
OccupancyGrid parse_map_text(const std::string& text, const std::string& source_name = "<map>");
/// Throws MapFileError if the file cannot be written.
void save_map_file(const std::string& path, const OccupancyGrid& grid);
std::string map_to_text(const OccupancyGrid& grid);

mbot_lcm_msgs::occupancy_grid_t to_lcm(const OccupancyGrid& grid, int64_t utime);
/// Throws MapFileError if the message's sizes disagree with its cell count or are invalid.
OccupancyGrid from_lcm(const mbot_lcm_msgs::occupancy_grid_t& msg);

}  // namespace botlab
