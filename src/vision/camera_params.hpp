#pragma once
// The camera's parameters (config section "camera"): the MBot camera's intrinsics at its native
// 1280 x 720 and the size frames are rendered / processed at (intrinsics scale with it). The mount
// (position and tilt) is not here: it comes from the URDF's camera_joint (vision/pinhole.hpp).
#include <string>

namespace botlab::vision {

struct CameraParams {
  int native_width = 1280;  // px, the MBot camera's sensor mode
  int native_height = 720;
  double fx = 1729.0;       // px, at the native size
  double fy = 1729.0;
  double cx = 668.0;
  double cy = 317.0;
  int width = 640;          // px, the size frames are rendered and processed at
  int height = 360;
  double fps = 20.0;        // frame rate (the simulator's camera)
  int jpeg_quality = 90;    // JPEG quality of published frames

  template <class V>
  void visit(V& v) {
    v("native_width", native_width, "camera sensor width (px) the intrinsics refer to");
    v("native_height", native_height, "camera sensor height (px)");
    v("fx", fx, "focal length x (px, native size)");
    v("fy", fy, "focal length y (px, native size)");
    v("cx", cx, "principal point x (px, native size)");
    v("cy", cy, "principal point y (px, native size)");
    v("width", width, "frame width (px); intrinsics are scaled to it");
    v("height", height, "frame height (px)");
    v("fps", fps, "frame rate (Hz)");
    v("jpeg_quality", jpeg_quality, "JPEG quality of published frames (1-100)");
  }
};

}  // namespace botlab::vision
