#pragma once
// The cone and block detector: a small YOLO-style ONNX model (tools/train_detector.py) run with
// OpenCV dnn on one thread, then non-maximum suppression. No I/O beyond loading the model.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/detection.hpp"

namespace botlab::vision {

class DetectorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The shipped model (src/vision/models/detector.onnx in the source tree, or $BOTLAB_DETECTOR_MODEL).
std::string default_model_path();

struct DetectorParams {
  std::string model;            // ONNX file; empty = default_model_path()
  int input_width = 320;        // px, the model's fixed input
  int input_height = 192;
  double score_threshold = 0.3; // class score (objectness x class probability)
  double nms_iou = 0.45;        // non-maximum suppression overlap

  template <class V>
  void visit(V& v) {
    v("model", model, "detector ONNX file (empty: the shipped model)");
    v("input_width", input_width, "model input width (px)");
    v("input_height", input_height, "model input height (px)");
    v("score_threshold", score_threshold, "minimum detection score");
    v("nms_iou", nms_iou, "non-maximum suppression IoU threshold");
  }
};

class Detector {
 public:
  /// Loads the model; throws DetectorError naming the file if it is missing or not loadable.
  explicit Detector(const DetectorParams& params);
  ~Detector();
  Detector(Detector&&) noexcept;
  Detector& operator=(Detector&&) noexcept;

  /// Detections in `bgr`'s pixels. Throws DetectorError if the image is empty or not 8-bit BGR.
  std::vector<Detection> detect(const cv::Mat& bgr);
  const DetectorParams& params() const { return params_; }

 private:
  DetectorParams params_;
  struct Net;  // cv::dnn::Net, kept out of this header
  std::unique_ptr<Net> net_;
  cv::Mat input_;
};

}  // namespace botlab::vision
