#include "vision/frame_codec.hpp"

#include <opencv2/imgcodecs.hpp>

namespace botlab::vision {

botlab_msgs::camera_frame_t encode_frame(const cv::Mat& bgr, const Intrinsics& k, int64_t utime, int jpeg_quality) {
  botlab_msgs::camera_frame_t msg;
  msg.utime = utime;
  msg.width = bgr.cols;
  msg.height = bgr.rows;
  msg.fx = static_cast<float>(k.fx);
  msg.fy = static_cast<float>(k.fy);
  msg.cx = static_cast<float>(k.cx);
  msg.cy = static_cast<float>(k.cy);
  msg.encoding = "jpeg";
  std::vector<uint8_t> buf;
  if (!cv::imencode(".jpg", bgr, buf, {cv::IMWRITE_JPEG_QUALITY, jpeg_quality})) throw FrameError("JPEG encoding failed");
  msg.data.assign(buf.begin(), buf.end());
  msg.num_bytes = static_cast<int32_t>(msg.data.size());
  msg.num_objects = 0;
  return msg;
}

cv::Mat decode_frame(const botlab_msgs::camera_frame_t& msg) {
  if (msg.encoding != "jpeg") throw FrameError("frame encoding '" + msg.encoding + "' is not supported (jpeg)");
  if (msg.data.empty()) throw FrameError("frame has no data");
  // libjpeg decodes a truncated stream into a partly grey image without an error: require the
  // start- and end-of-image markers.
  const auto& d = msg.data;
  if (d.size() < 4 || d[0] != 0xFF || d[1] != 0xD8 || d[d.size() - 2] != 0xFF || d[d.size() - 1] != 0xD9)
    throw FrameError("frame is not a valid JPEG (" + std::to_string(d.size()) + " bytes, no start or end of image marker)");
  cv::Mat img;
  try {
    img = cv::imdecode(msg.data, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw FrameError(std::string("frame is not a valid JPEG: ") + e.what());
  }
  if (img.empty()) throw FrameError("frame is not a valid JPEG (" + std::to_string(msg.data.size()) + " bytes)");
  if (img.cols != msg.width || img.rows != msg.height)
    throw FrameError("frame JPEG is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) + " but the message says " +
                     std::to_string(msg.width) + "x" + std::to_string(msg.height));
  return img;
}

}  // namespace botlab::vision
