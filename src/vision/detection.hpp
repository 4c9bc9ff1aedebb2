#pragma once
// A detected object's box in frame pixels, and the box arithmetic detection and evaluation share.
#include <vector>

#include <opencv2/core/types.hpp>

namespace botlab::vision {

struct Detection {
  int class_id = 0;
  float score = 0.0f;
  cv::Rect2f box;  // frame pixels
};

/// Intersection over union of two boxes (0 if either is empty).
double iou(const cv::Rect2f& a, const cv::Rect2f& b);

/// Greedy non-maximum suppression within each class: keeps the highest-scoring box and drops
/// same-class boxes overlapping it by more than `iou_threshold`. Output sorted by score.
std::vector<Detection> non_max_suppression(std::vector<Detection> detections, double iou_threshold);

}  // namespace botlab::vision
