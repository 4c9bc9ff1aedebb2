// mbot_vision: cones (detector + ground-plane ranging) and AprilTag blocks from camera frames.
//   frames from the simulator's CAMERA_FRAME (default), a V4L2 camera (--device /dev/video0) or a
//   video file (--video FILE); out: MBOT_CONE_ARRAY and MBOT_APRILTAG_ARRAY (upstream's
//   convention, camera frame, mm), VISION_CONES (robot and map frames; map when SLAM_POSE is
//   there), and with --annotate the annotated frames on VISION_ANNOTATED.
// A frame that cannot be used (corrupt JPEG, wrong size) is logged and skipped; a missing model
// is logged and the process runs tags only.
#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <atomic>
#include <csignal>
#include <optional>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <spdlog/spdlog.h>

#include "common/channels.hpp"
#include "common/cli.hpp"
#include "common/lcm_bus.hpp"
#include "common/params.hpp"
#include "common/run_main.hpp"
#include "common/time.hpp"
#include "vision/frame_codec.hpp"
#include "vision/object_classes.hpp"
#include "vision/vision_messages.hpp"
#include "vision/vision_pipeline.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

cv::Mat annotate(const cv::Mat& bgr, const botlab::vision::VisionResult& r) {
  using namespace botlab::vision;
  cv::Mat out = bgr.clone();
  for (const ConeResult& c : r.cones) {
    cv::rectangle(out, c.detection.box, cv::Scalar(0, 255, 0), 1);
    const double z = c.range.ground_optical ? c.range.ground_optical->z() : c.range.box_height_optical.z();
    cv::putText(out, std::string(kClassNames[c.detection.class_id]) + " " + std::to_string(static_cast<int>(z * 1000)) + "mm",
                c.detection.box.tl() + cv::Point2f(0, -3), cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(0, 255, 0));
  }
  for (const Detection& b : r.blocks) cv::rectangle(out, b.box, cv::Scalar(255, 128, 0), 1);
  for (const TagDetection& t : r.tags)
    for (int i = 0; i < 4; ++i) cv::line(out, t.corners[i], t.corners[(i + 1) % 4], cv::Scalar(0, 0, 255), 1);
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace botlab;
  cli::App app{"mbot_vision: cones and AprilTag blocks from the camera (CAMERA_FRAME, V4L2 or a video file)"};
  std::string url, device, video;
  add_lcm_url_option(app, url);
  app.add_option("--device", device, "V4L2 camera (e.g. /dev/video0) instead of CAMERA_FRAME");
  app.add_option("--video", video, "video file instead of CAMERA_FRAME");
  bool annotate_frames = false;
  app.add_flag("--annotate", annotate_frames, "publish annotated frames on VISION_ANNOTATED");
  double duration_s = 0.0;
  app.add_option("--duration", duration_s, "exit after this many seconds (0 = until SIGINT/SIGTERM or the video's end)");
  vision::VisionParams params;
  params::Binder binder(app);
  binder.bind("vision", params);
  return run_main(app, argc, argv, "mbot_vision", [&] {
    try {
      if (!binder.apply()) return 0;
    } catch (const params::ParamError& e) {
      spdlog::error("{}", e.what());
      return 2;
    }
    if (!device.empty() && !video.empty()) {
      spdlog::error("give at most one of --device and --video");
      return 2;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    LcmBus bus(resolve_lcm_url(url));
    vision::VisionPipeline pipeline(vision::default_camera(params.camera), params);
    if (!pipeline.has_detector()) spdlog::error("{}; running without the cone detector (AprilTags only)", pipeline.detector_error());
    const vision::Intrinsics& k = pipeline.camera().intrinsics();
    std::optional<Pose2D> map_pose;
    bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kSlamPose, [&](const mbot_lcm_msgs::pose2D_t& p) {
      map_pose = Pose2D{p.x, p.y, p.theta};
    });
    int64_t frames = 0, rejected = 0, cones = 0, tags = 0;
    auto handle = [&](const cv::Mat& bgr, int64_t utime) {
      const vision::VisionResult r = pipeline.process(bgr, map_pose);
      bus.publish(channels::kConeArray, vision::to_cone_array(r, utime));
      bus.publish(channels::kAprilTagArray, vision::to_apriltag_array(r, utime));
      bus.publish(channels::kVisionCones, vision::to_vision_cones(r, utime));
      if (annotate_frames) bus.publish("VISION_ANNOTATED", vision::encode_frame(annotate(bgr, r), k, utime));
      ++frames;
      cones += static_cast<int64_t>(r.cones.size());
      tags += static_cast<int64_t>(r.tags.size());
    };
    auto reject = [&](const std::exception& e) {
      ++rejected;
      spdlog::error("frame skipped: {}", e.what());
    };
    Stopwatch clock;
    auto time_up = [&] { return g_stop || (duration_s > 0.0 && clock.elapsed_us() > duration_s * 1e6); };
    if (device.empty() && video.empty()) {
      bus.subscribe<botlab_msgs::camera_frame_t>(channels::kCameraFrame, [&](const botlab_msgs::camera_frame_t& msg) {
        try {
          handle(vision::decode_frame(msg), msg.utime);
        } catch (const std::exception& e) {
          reject(e);
        }
      });
      spdlog::info("mbot_vision: reading {} ({}x{})", channels::kCameraFrame, k.width, k.height);
      while (!time_up()) bus.handle_timeout(100);
    } else {
      cv::VideoCapture cap;
      if (!device.empty()) {
        cap.open(device, cv::CAP_V4L2);
        cap.set(cv::CAP_PROP_FRAME_WIDTH, params.camera.native_width);
        cap.set(cv::CAP_PROP_FRAME_HEIGHT, params.camera.native_height);
        cap.set(cv::CAP_PROP_FPS, params.camera.fps);
      } else {
        cap.open(video);
      }
      if (!cap.isOpened()) throw std::runtime_error("cannot open " + (device.empty() ? video : device));
      cv::Mat raw, frame;
      while (!time_up()) {
        if (!cap.read(raw) || raw.empty()) {
          if (!video.empty()) break;
          spdlog::warn("no frame from {}", device);
          continue;
        }
        bus.handle_timeout(0);
        try {
          // Frames of the camera's aspect ratio are resized to the processing size.
          if (raw.cols * k.height == raw.rows * k.width && raw.cols != k.width)
            cv::resize(raw, frame, cv::Size(k.width, k.height), 0, 0, cv::INTER_AREA);
          else
            frame = raw;
          handle(frame, now_utime());
        } catch (const std::exception& e) {
          reject(e);
        }
      }
    }
    spdlog::info("mbot_vision: {} frames, {} skipped, {} cones, {} tags", frames, rejected, cones, tags);
    return 0;
  });
}
