#pragma once
// Pictures for reports: an occupancy grid rendered with paths, points and poses drawn in world
// coordinates (+y up), and a simple line plot with axes for time series and XY traces.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"

namespace botlab::viz {

struct Color {
  int r = 0, g = 0, b = 0;
};
inline constexpr Color kBlue{31, 119, 180};
inline constexpr Color kOrange{255, 127, 14};
inline constexpr Color kGreen{44, 160, 44};
inline constexpr Color kRed{214, 39, 40};
inline constexpr Color kPurple{148, 103, 189};
inline constexpr Color kBlack{0, 0, 0};

class GridImage {
 public:
  /// Occupied (log-odds > 0) dark, free light, unknown grey; `scale` pixels per cell.
  explicit GridImage(const OccupancyGrid& grid, int scale = 2);

  void draw_path(const std::vector<Point2>& points, Color color, int thickness = 1);
  void draw_points(const std::vector<Point2>& points, Color color, int radius = 1);
  void draw_pose(const Pose2D& pose, Color color, double arrow_length_m = 0.15);
  /// Throws std::runtime_error if the file cannot be written.
  void save(const std::string& path) const;
  const cv::Mat& image() const { return image_; }

 private:
  cv::Point to_pixel(double x, double y) const;
  OccupancyGrid geometry_;  // only the header is used after construction
  int scale_;
  cv::Mat image_;
};

/// A minimal line plot: several named series on shared axes, with ticks and a legend.
class LinePlot {
 public:
  LinePlot(std::string title, std::string x_label, std::string y_label);
  void add_series(const std::string& name, const std::vector<double>& x, const std::vector<double>& y, Color color);
  /// Equal scale on both axes (for XY traces in metres).
  void set_equal_aspect(bool equal) { equal_aspect_ = equal; }
  /// Throws std::runtime_error if the file cannot be written.
  void save(const std::string& path, int width = 900, int height = 650) const;

 private:
  struct Series {
    std::string name;
    std::vector<double> x, y;
    Color color;
  };
  std::string title_, x_label_, y_label_;
  std::vector<Series> series_;
  bool equal_aspect_ = false;
};

}  // namespace botlab::viz
