#include "vision/hsv_baseline.hpp"

#include <array>

#include <opencv2/imgproc.hpp>

namespace botlab::vision {

namespace {
struct HueRange {
  int class_id;
  int lo, hi;  // OpenCV hue, 0..179
};
// blue, green, pink, red (wraps), yellow
const std::array<HueRange, 6> kRanges = {HueRange{0, 100, 130}, HueRange{1, 45, 85}, HueRange{2, 140, 170},
                                         HueRange{3, 0, 8},     HueRange{3, 172, 179}, HueRange{4, 20, 35}};
}  // namespace

std::vector<Detection> detect_hsv(const cv::Mat& bgr, const HsvBaselineParams& params) {
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  std::vector<Detection> out;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3));
  for (int cls = 0; cls < 5; ++cls) {
    cv::Mat mask(hsv.size(), CV_8U, cv::Scalar(0));
    for (const HueRange& r : kRanges) {
      if (r.class_id != cls) continue;
      cv::Mat m;
      cv::inRange(hsv, cv::Scalar(r.lo, params.min_saturation, params.min_value), cv::Scalar(r.hi, 255, 255), m);
      mask |= m;
    }
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel);
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    for (int i = 1; i < n; ++i) {
      const int area = stats.at<int>(i, cv::CC_STAT_AREA);
      if (area < params.min_area) continue;
      const cv::Rect r(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP), stats.at<int>(i, cv::CC_STAT_WIDTH),
                       stats.at<int>(i, cv::CC_STAT_HEIGHT));
      // A cone fills about half its box; score by how close the fill is to that.
      const double fill = static_cast<double>(area) / r.area();
      out.push_back(Detection{cls, static_cast<float>(std::max(0.05, 1.0 - std::abs(fill - 0.5))), cv::Rect2f(r)});
    }
  }
  return out;
}

}  // namespace botlab::vision
