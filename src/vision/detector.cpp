#include "vision/detector.hpp"

#include <cstdlib>
#include <filesystem>

#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "vision/object_classes.hpp"

namespace botlab::vision {

struct Detector::Net {
  cv::dnn::Net net;
};

std::string default_model_path() {
  if (const char* env = std::getenv("BOTLAB_DETECTOR_MODEL")) return env;
  return std::string(BOTLAB_REPO_DIR) + "/src/vision/models/detector.onnx";
}

Detector::Detector(const DetectorParams& params) : params_(params) {
  if (params_.model.empty()) params_.model = default_model_path();
  if (!std::filesystem::is_regular_file(params_.model))
    throw DetectorError("detector model '" + params_.model + "' does not exist (see tools/train_detector.py)");
  if (params_.input_width <= 0 || params_.input_height <= 0 || params_.input_width % 8 || params_.input_height % 8)
    throw DetectorError("detector input size must be positive multiples of 8");
  try {
    net_ = std::make_unique<Net>(Net{cv::dnn::readNetFromONNX(params_.model)});
  } catch (const cv::Exception& e) {
    throw DetectorError("detector model '" + params_.model + "' cannot be loaded: " + e.what());
  }
  if (net_->net.empty()) throw DetectorError("detector model '" + params_.model + "' is empty");
  net_->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
}

Detector::~Detector() = default;
Detector::Detector(Detector&&) noexcept = default;
Detector& Detector::operator=(Detector&&) noexcept = default;

std::vector<Detection> Detector::detect(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw DetectorError("detector: expected a non-empty 8-bit BGR image");
  // Letterbox as in training: scale to fit, top-left aligned, grey padding.
  const double scale = std::min(static_cast<double>(params_.input_width) / bgr.cols,
                                static_cast<double>(params_.input_height) / bgr.rows);
  const int w = std::max(1, static_cast<int>(std::lround(bgr.cols * scale)));
  const int h = std::max(1, static_cast<int>(std::lround(bgr.rows * scale)));
  input_.create(params_.input_height, params_.input_width, CV_8UC3);
  input_.setTo(cv::Scalar(114, 114, 114));
  cv::resize(bgr, input_(cv::Rect(0, 0, w, h)), cv::Size(w, h), 0, 0, cv::INTER_AREA);
  const cv::Mat blob = cv::dnn::blobFromImage(input_, 1.0 / 255.0, cv::Size(), cv::Scalar(), /*swapRB=*/true, false);
  net_->net.setInput(blob);
  cv::Mat out = net_->net.forward();  // 1 x N x (4 + C)
  if (out.dims != 3 || out.size[2] != 4 + kNumClasses)
    throw DetectorError("detector model '" + params_.model + "' has an unexpected output shape");
  const int n = out.size[1];
  const float* p = out.ptr<float>();
  const double sx = static_cast<double>(w) / bgr.cols, sy = static_cast<double>(h) / bgr.rows;
  std::vector<Detection> found;
  for (int i = 0; i < n; ++i, p += 4 + kNumClasses) {
    int best = 0;
    for (int c = 1; c < kNumClasses; ++c)
      if (p[4 + c] > p[4 + best]) best = c;
    if (p[4 + best] < params_.score_threshold) continue;
    const double cx = p[0] / sx, cy = p[1] / sy, bw = p[2] / sx, bh = p[3] / sy;
    cv::Rect2f box(static_cast<float>(cx - 0.5 * bw), static_cast<float>(cy - 0.5 * bh), static_cast<float>(bw),
                   static_cast<float>(bh));
    box &= cv::Rect2f(0.0f, 0.0f, static_cast<float>(bgr.cols), static_cast<float>(bgr.rows));
    if (box.area() <= 0.0f) continue;
    found.push_back(Detection{best, p[4 + best], box});
  }
  return non_max_suppression(std::move(found), params_.nms_iou);
}

}  // namespace botlab::vision
