// Frames per second on one core: the detector alone (its 320 x 192 input) and mbot_vision's
// whole work per frame (JPEG decode, detector, ranging, AprilTags, the three messages).
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include "sim/camera_renderer.hpp"
#include "sim/camera_stream.hpp"
#include "vision/frame_codec.hpp"
#include "vision/vision_messages.hpp"
#include "vision/vision_pipeline.hpp"

namespace {
using namespace botlab;

sim::RenderedFrame scene(const vision::PinholeCamera& cam) {
  sim::SceneObjects objects;
  objects.cones = {sim::Cone{0.6, 0.0, 3}, sim::Cone{1.0, 0.25, 0}, sim::Cone{1.3, -0.3, 4}, sim::Cone{1.6, 0.5, 1}};
  objects.blocks = {sim::Block{0.8, -0.1, 3.0, 5}};
  const sim::World world = sim::World::from_segments({sim::Segment{{2.5, -2}, {2.5, 2}}});
  return sim::CameraRenderer(cam).render(world, objects, Pose2D{});
}

void BM_Detector(benchmark::State& state) {
  cv::setNumThreads(1);
  const vision::PinholeCamera cam = vision::default_camera();
  const sim::RenderedFrame f = scene(cam);
  vision::Detector detector(vision::DetectorParams{});
  for (auto _ : state) benchmark::DoNotOptimize(detector.detect(f.bgr));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Detector)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WholeFrame(benchmark::State& state) {
  cv::setNumThreads(1);
  const vision::PinholeCamera cam = vision::default_camera();
  const botlab_msgs::camera_frame_t msg = sim::to_camera_frame(scene(cam), cam.intrinsics(), 1, 90);
  vision::VisionPipeline pipeline(cam, vision::VisionParams{});
  for (auto _ : state) {
    const vision::VisionResult r = pipeline.process(vision::decode_frame(msg), Pose2D{});
    benchmark::DoNotOptimize(vision::to_cone_array(r, 1));
    benchmark::DoNotOptimize(vision::to_apriltag_array(r, 1));
    benchmark::DoNotOptimize(vision::to_vision_cones(r, 1));
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WholeFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
