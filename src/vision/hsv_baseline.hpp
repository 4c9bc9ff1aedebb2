#pragma once
// The colour-threshold baseline the detector is compared with: each cone colour is a fixed HSV
// range; blobs of it (after an opening) become boxes scored by their fill. It finds no blocks.
#include <vector>

#include <opencv2/core.hpp>

#include "vision/detection.hpp"

namespace botlab::vision {

struct HsvBaselineParams {
  int min_area = 30;          // px
  int min_saturation = 110;   // 0..255
  int min_value = 60;
};

std::vector<Detection> detect_hsv(const cv::Mat& bgr, const HsvBaselineParams& params = {});

}  // namespace botlab::vision
