#include "common/grid_image.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace botlab::viz {
namespace {
cv::Scalar bgr(Color c) { return cv::Scalar(c.b, c.g, c.r); }

void write_png(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": cannot write image: " + e.what());
  }
  if (!ok) throw std::runtime_error(path + ": cannot write image");
}

std::string format_tick(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}

// A "nice" tick step for a range (1, 2 or 5 times a power of ten).
double nice_step(double range, int target_ticks) {
  if (!(range > 0)) return 1.0;
  const double raw = range / target_ticks;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * mag >= raw) return m * mag;
  }
  return 10.0 * mag;
}
}  // namespace

GridImage::GridImage(const OccupancyGrid& grid, int scale) : geometry_(grid), scale_(std::max(1, scale)) {
  image_ = cv::Mat(grid.height() * scale_, grid.width() * scale_, CV_8UC3);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const int v = grid(x, y);
      // Map log-odds to shade: -128 -> 255 (free, white), 0 -> 160 (unknown), 127 -> 0 (occupied).
      const int shade = v > 0 ? 160 - (160 * v) / 127 : 160 + (95 * -v) / 128;
      const cv::Rect r(x * scale_, (grid.height() - 1 - y) * scale_, scale_, scale_);
      image_(r).setTo(cv::Scalar(shade, shade, shade));
    }
  }
}

cv::Point GridImage::to_pixel(double x, double y) const {
  const Point2 g = geometry_.world_to_grid(x, y);
  return {static_cast<int>(std::lround(g.x * scale_)),
          static_cast<int>(std::lround((geometry_.height() - g.y) * scale_))};
}

void GridImage::draw_path(const std::vector<Point2>& points, Color color, int thickness) {
  for (size_t i = 1; i < points.size(); ++i) {
    cv::line(image_, to_pixel(points[i - 1].x, points[i - 1].y), to_pixel(points[i].x, points[i].y), bgr(color),
             thickness, cv::LINE_AA);
  }
}

void GridImage::draw_points(const std::vector<Point2>& points, Color color, int radius) {
  for (const auto& p : points) {
    cv::circle(image_, to_pixel(p.x, p.y), radius, bgr(color), cv::FILLED);
  }
}

void GridImage::draw_pose(const Pose2D& pose, Color color, double arrow_length_m) {
  const cv::Point a = to_pixel(pose.x, pose.y);
  const cv::Point b = to_pixel(pose.x + arrow_length_m * std::cos(pose.theta),
                               pose.y + arrow_length_m * std::sin(pose.theta));
  cv::arrowedLine(image_, a, b, bgr(color), 2, cv::LINE_AA, 0, 0.3);
}

void GridImage::save(const std::string& path) const { write_png(path, image_); }

LinePlot::LinePlot(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

void LinePlot::add_series(const std::string& name, const std::vector<double>& x, const std::vector<double>& y,
                          Color color) {
  Series s{name, x, y, color};
  const size_t n = std::min(x.size(), y.size());
  s.x.resize(n);
  s.y.resize(n);
  series_.push_back(std::move(s));
}

void LinePlot::save(const std::string& path, int width, int height) const {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 80, right = 20, top = 40, bottom = 60;
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const auto& s : series_) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.y[i]);
      ymax = std::max(ymax, s.y[i]);
    }
  }
  if (!std::isfinite(xmin)) {
    xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  }
  if (xmax - xmin < 1e-12) xmin -= 0.5, xmax += 0.5;
  if (ymax - ymin < 1e-12) ymin -= 0.5, ymax += 0.5;
  const double xpad = 0.03 * (xmax - xmin), ypad = 0.05 * (ymax - ymin);
  xmin -= xpad, xmax += xpad, ymin -= ypad, ymax += ypad;
  const int pw = width - left - right, ph = height - top - bottom;
  if (equal_aspect_) {
    const double sx = (xmax - xmin) / pw, sy = (ymax - ymin) / ph;
    const double s = std::max(sx, sy);
    const double cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);
    xmin = cx - 0.5 * s * pw, xmax = cx + 0.5 * s * pw;
    ymin = cy - 0.5 * s * ph, ymax = cy + 0.5 * s * ph;
  }
  auto px = [&](double x, double y) {
    return cv::Point(left + static_cast<int>((x - xmin) / (xmax - xmin) * pw),
                     top + ph - static_cast<int>((y - ymin) / (ymax - ymin) * ph));
  };
  const cv::Scalar grey(200, 200, 200), black(0, 0, 0);
  const double xs = nice_step(xmax - xmin, 8), ys = nice_step(ymax - ymin, 6);
  for (double t = std::ceil(xmin / xs) * xs; t <= xmax; t += xs) {
    cv::line(img, px(t, ymin), px(t, ymax), grey, 1);
    cv::putText(img, format_tick(std::abs(t) < 1e-12 ? 0.0 : t), px(t, ymin) + cv::Point(-15, 20),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv::LINE_AA);
  }
  for (double t = std::ceil(ymin / ys) * ys; t <= ymax; t += ys) {
    cv::line(img, px(xmin, t), px(xmax, t), grey, 1);
    cv::putText(img, format_tick(std::abs(t) < 1e-12 ? 0.0 : t), px(xmin, t) + cv::Point(-70, 5),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv::LINE_AA);
  }
  cv::rectangle(img, px(xmin, ymax), px(xmax, ymin), black, 1);
  for (const auto& s : series_) {
    for (size_t i = 1; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i - 1] + s.y[i - 1] + s.x[i] + s.y[i])) continue;
      cv::line(img, px(s.x[i - 1], s.y[i - 1]), px(s.x[i], s.y[i]), bgr(s.color), 2, cv::LINE_AA);
    }
  }
  cv::putText(img, title_, cv::Point(left, 28), cv::FONT_HERSHEY_SIMPLEX, 0.7, black, 2, cv::LINE_AA);
  cv::putText(img, x_label_, cv::Point(left + pw / 2 - 40, height - 15), cv::FONT_HERSHEY_SIMPLEX, 0.55, black, 1,
              cv::LINE_AA);
  cv::putText(img, y_label_, cv::Point(5, top - 8), cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
  int ly = top + 20;
  for (const auto& s : series_) {
    cv::line(img, cv::Point(left + pw - 170, ly - 5), cv::Point(left + pw - 140, ly - 5), bgr(s.color), 3);
    cv::putText(img, s.name, cv::Point(left + pw - 130, ly), cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
    ly += 22;
  }
  write_png(path, img);
}

}  // namespace botlab::viz
