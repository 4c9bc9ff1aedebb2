#include "sim/camera_stream.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "vision/frame_codec.hpp"
#include "vision/object_classes.hpp"
#include "vision/tag_detector.hpp"

namespace botlab::sim {

CameraStream::CameraStream(CameraRenderer renderer, SceneObjects objects, CameraStreamOptions options, uint64_t seed)
    : renderer_(std::move(renderer)), objects_(std::move(objects)), options_(options), seed_(seed) {
  if (!(options_.fps > 0.0 && options_.fps <= 1000.0)) throw std::invalid_argument("camera fps must be in (0, 1000]");
}

std::optional<botlab_msgs::camera_frame_t> CameraStream::advance(const StampedPose& from, const StampedPose& to,
                                                                 const World& world) {
  const int64_t period = static_cast<int64_t>(std::llround(1e6 / options_.fps));
  if (next_utime_ < 0) next_utime_ = from.utime;
  if (to.utime < next_utime_) return std::nullopt;
  while (next_utime_ <= to.utime) next_utime_ += period;
  RenderConditions c = options_.conditions;
  const double dt = static_cast<double>(to.utime - from.utime) * 1e-6;
  if (dt > 0.0) {
    c.linear_speed = std::hypot(to.pose.x - from.pose.x, to.pose.y - from.pose.y) / dt;
    c.angular_speed = std::remainder(to.pose.theta - from.pose.theta, 2 * M_PI) / dt;
  }
  c.seed = seed_ * 1000003ULL + static_cast<uint64_t>(frames_);
  ++frames_;
  const RenderedFrame frame = renderer_.render(world, objects_, to.pose, c);
  return to_camera_frame(frame, renderer_.camera().intrinsics(), to.utime, options_.jpeg_quality);
}

botlab_msgs::camera_frame_t to_camera_frame(const RenderedFrame& frame, const vision::Intrinsics& k, int64_t utime,
                                            int jpeg_quality) {
  botlab_msgs::camera_frame_t msg = vision::encode_frame(frame.bgr, k, utime, jpeg_quality);
  for (const TruthObject& t : frame.objects) {
    botlab_msgs::camera_object_t o{};
    o.name = vision::kClassNames[t.class_id];
    o.class_id = t.class_id;
    o.tag_id = t.tag_id;
    o.box[0] = static_cast<float>(t.box.x);
    o.box[1] = static_cast<float>(t.box.y);
    o.box[2] = static_cast<float>(t.box.width);
    o.box[3] = static_cast<float>(t.box.height);
    const auto q = vision::quaternion_of(t.tag_rotation_optical);
    for (int i = 0; i < 3; ++i) {
      o.position[i] = static_cast<float>(t.position_optical[i]);
      o.tag_position[i] = static_cast<float>(t.tag_position_optical[i]);
    }
    for (int i = 0; i < 4; ++i) o.tag_quat[i] = static_cast<float>(q[i]);
    msg.objects.push_back(o);
  }
  msg.num_objects = static_cast<int32_t>(msg.objects.size());
  return msg;
}

}  // namespace botlab::sim
