// sim_camera_dataset: renders random camera scenes into a YOLO-format dataset:
//   DIR/images/NNNNNN.jpg, DIR/labels/NNNNNN.txt ("class cx cy w h", normalised), DIR/classes.txt,
//   DIR/truth/NNNNNN.txt (object poses, sim/camera_dataset.hpp), DIR/worlds/NNNNNN.world.
//   sim_camera_dataset --out DIR --count N --seed S [--first I]
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include "common/cli.hpp"
#include "common/params.hpp"
#include "common/run_main.hpp"
#include "sim/camera_dataset.hpp"
#include "vision/vision_pipeline.hpp"
#include "vision/object_classes.hpp"

int main(int argc, char** argv) {
  using namespace botlab;
  cli::App app{"sim_camera_dataset: random camera scenes as a YOLO-format dataset with ground truth"};
  std::string out;
  int count = 100;
  long long seed = 1, first = 0;
  app.add_option("--out", out, "output directory")->required();
  app.add_option("--count", count, "number of images")->check(cli::Range(1, 1000000));
  app.add_option("--seed", seed, "scene stream seed");
  app.add_option("--first", first, "index of the first scene");
  vision::VisionParams vision_params;  // its camera section
  params::Binder binder(app);
  binder.bind("vision", vision_params);
  return run_main(app, argc, argv, "sim_camera_dataset", [&] {
    if (!binder.apply()) return 0;
    const vision::CameraParams& camera_params = vision_params.camera;
    const vision::PinholeCamera camera = vision::default_camera(camera_params);
    const sim::CameraRenderer renderer(camera);
    namespace fs = std::filesystem;
    for (const char* d : {"images", "labels", "truth", "worlds"}) fs::create_directories(fs::path(out) / d);
    {
      std::ofstream classes(fs::path(out) / "classes.txt");
      for (const char* n : vision::kClassNames) classes << n << "\n";
    }
    int objects = 0;
    for (int i = 0; i < count; ++i) {
      const uint64_t index = static_cast<uint64_t>(first + i);
      const sim::CameraScene scene = sim::random_camera_scene(camera, static_cast<uint64_t>(seed), index);
      const sim::RenderedFrame frame = renderer.render(scene.world, scene.objects, scene.robot, scene.conditions);
      const std::string stem = fmt::format("{:06d}", index);
      if (!cv::imwrite((fs::path(out) / "images" / (stem + ".jpg")).string(), frame.bgr,
                       {cv::IMWRITE_JPEG_QUALITY, camera_params.jpeg_quality}))
        throw std::runtime_error("cannot write images to " + out);
      std::ofstream(fs::path(out) / "labels" / (stem + ".txt")) << sim::yolo_labels(frame, frame.bgr.cols, frame.bgr.rows);
      std::ofstream(fs::path(out) / "truth" / (stem + ".txt")) << sim::truth_lines(frame);
      std::ofstream(fs::path(out) / "worlds" / (stem + ".world"))
          << sim::world_to_text(scene.world) << sim::scene_objects_to_text(scene.objects)
          << fmt::format("# robot {} {} {}\n", scene.robot.x, scene.robot.y, scene.robot.theta);
      objects += static_cast<int>(frame.objects.size());
    }
    spdlog::info("wrote {} images with {} objects to {}", count, objects, out);
    return 0;
  });
}
