#pragma once
// The simulator's camera at its frame rate: given the simulated clock and the robot's true motion,
// renders a frame when one is due (motion blur from the robot's speed over the step) and returns
// it as a camera_frame_t (JPEG, intrinsics, ground truth). No I/O: mbot_sim publishes it.
#include <cstdint>
#include <optional>

#include <botlab_msgs/camera_frame_t.hpp>

#include "common/pose2d.hpp"
#include "sim/camera_renderer.hpp"

namespace botlab::sim {

struct CameraStreamOptions {
  double fps = 20.0;
  int jpeg_quality = 90;
  RenderConditions conditions;  // lighting and noise; speeds are set from the motion
};

class CameraStream {
 public:
  CameraStream(CameraRenderer renderer, SceneObjects objects, CameraStreamOptions options, uint64_t seed = 1);

  /// The frame due in (from.utime, to.utime], if any, rendered at the pose at `to`.
  std::optional<botlab_msgs::camera_frame_t> advance(const StampedPose& from, const StampedPose& to, const World& world);
  int64_t frames() const { return frames_; }

 private:
  CameraRenderer renderer_;
  SceneObjects objects_;
  CameraStreamOptions options_;
  uint64_t seed_;
  int64_t next_utime_ = -1;
  int64_t frames_ = 0;
};

/// The message of a rendered frame: JPEG, intrinsics and ground truth.
botlab_msgs::camera_frame_t to_camera_frame(const RenderedFrame& frame, const vision::Intrinsics& k, int64_t utime,
                                            int jpeg_quality);

}  // namespace botlab::sim
