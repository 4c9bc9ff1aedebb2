#pragma once
// camera_frame_t <-> images: JPEG encoding with the intrinsics and ground truth, and decoding
// that rejects what is not a usable frame with a FrameError saying why.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <botlab_msgs/camera_frame_t.hpp>
#include <opencv2/core.hpp>

#include "vision/pinhole.hpp"

namespace botlab::vision {

class FrameError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A JPEG frame message (no objects; append them to msg.objects and set num_objects).
botlab_msgs::camera_frame_t encode_frame(const cv::Mat& bgr, const Intrinsics& k, int64_t utime, int jpeg_quality = 90);

/// The BGR image of a frame. Throws FrameError if the encoding is not JPEG, the data do not decode,
/// or the image's size differs from the message's width x height.
cv::Mat decode_frame(const botlab_msgs::camera_frame_t& msg);

}  // namespace botlab::vision
