// vision_eval: scores the detector and the HSV colour-threshold baseline on a YOLO-format set
// (images/, labels/ "class cx cy w h" normalised, classes.txt), and, where the set has the
// simulator's truth/ (sim_camera_dataset), the cone position error by range (ground plane and box
// height) and the AprilTag pose error. Writes pictures with predicted and true boxes (--pictures).
// The last line is "mAP50 <value>" (the detector's).
//   vision_eval --dataset DIR [--pictures OUT] [--vision.detector.model FILE]
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <spdlog/spdlog.h>

#include "common/cli.hpp"
#include "common/params.hpp"
#include "common/run_main.hpp"
#include "vision/evaluation.hpp"
#include "vision/hsv_baseline.hpp"
#include "vision/object_classes.hpp"
#include "vision/vision_pipeline.hpp"

namespace fs = std::filesystem;
using namespace botlab;
using namespace botlab::vision;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct ErrorStats {
  std::vector<double> abs_m, rel;
  void add(double err, double range) {
    abs_m.push_back(err);
    rel.push_back(err / range);
  }
  static double median(std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  }
  static double p90(std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<size_t>(0.9 * static_cast<double>(v.size())))];
  }
};

void print_map(const char* name, const MapReport& r) {
  std::printf("%s: mAP@0.5 %.4f  mAP@0.5:0.95 %.4f\n", name, r.map50, r.map50_95);
  for (const auto& [c, v] : r.ap50) std::printf("  %-12s AP50 %.4f  AP50:95 %.4f\n", kClassNames[c], v, r.ap50_95.at(c));
}

}  // namespace

int main(int argc, char** argv) {
  cli::App app{"vision_eval: detector and HSV baseline mAP, cone range error and tag pose error on a YOLO-format set"};
  std::string dataset, pictures;
  int max_pictures = 24;
  app.add_option("--dataset", dataset, "YOLO-format directory (images/, labels/, classes.txt)")->required();
  app.add_option("--pictures", pictures, "write pictures with predicted (green) and true (red) boxes here");
  app.add_option("--max-pictures", max_pictures, "pictures to write");
  VisionParams params;
  params::Binder binder(app);
  binder.bind("vision", params);
  return run_main(app, argc, argv, "vision_eval", [&] {
    if (!binder.apply()) return 0;
    const fs::path root(dataset);
    // Class names of the set -> ours (sets made elsewhere may order them differently).
    std::vector<int> class_map;
    for (std::istringstream in(read_text(root / "classes.txt")); !in.eof();) {
      std::string name;
      if (!std::getline(in, name)) break;
      if (name.empty()) continue;
      const auto id = class_from_name(name);
      class_map.push_back(id.value_or(-1));
      if (!id) spdlog::warn("class '{}' of {} is not one of ours; its labels are ignored", name, dataset);
    }
    if (class_map.empty()) throw std::runtime_error(dataset + "/classes.txt is missing or empty");
    std::vector<fs::path> images;
    for (const auto& e : fs::directory_iterator(root / "images"))
      if (e.path().extension() == ".jpg" || e.path().extension() == ".png") images.push_back(e.path());
    std::sort(images.begin(), images.end());
    if (images.empty()) throw std::runtime_error(dataset + "/images holds no .jpg or .png");

    Detector detector(params.detector);
    const PinholeCamera camera = default_camera(params.camera);
    const ConeRanger ranger(camera);
    const TagDetector tags(camera.intrinsics(), params.tags);
    if (!pictures.empty()) fs::create_directories(pictures);

    EvalSet det_set, hsv_set;
    const std::vector<double> edges = {0.3, 0.5, 1.0, 1.5, 2.0, 2.6};
    std::vector<ErrorStats> ground(edges.size() - 1), box_height(edges.size() - 1);
    ErrorStats tag_pos_near, tag_pos_all;
    std::vector<double> tag_rot_near, tag_rot_all;
    int tags_expected_near = 0, tags_found_near = 0, with_truth = 0, written = 0;
    for (const fs::path& img_path : images) {
      const cv::Mat bgr = cv::imread(img_path.string(), cv::IMREAD_COLOR);
      if (bgr.empty()) {
        spdlog::warn("{}: cannot read, skipped", img_path.string());
        continue;
      }
      const fs::path label_path = root / "labels" / (img_path.stem().string() + ".txt");
      std::vector<Detection> labels;
      std::vector<ObjectTruth> truth;
      if (fs::exists(label_path)) {
        for (Detection d : parse_yolo_labels(read_text(label_path), bgr.cols, bgr.rows, label_path.string())) {
          if (d.class_id >= static_cast<int>(class_map.size()) || class_map[d.class_id] < 0) continue;
          d.class_id = class_map[d.class_id];
          labels.push_back(d);
        }
        const fs::path truth_path = root / "truth" / (img_path.stem().string() + ".txt");
        if (fs::exists(truth_path)) truth = parse_truth(read_text(truth_path), truth_path.string());
        if (truth.size() != labels.size()) truth.clear();
      }
      const std::vector<Detection> dets = detector.detect(bgr);
      const std::vector<Detection> hsv = detect_hsv(bgr);
      det_set.detections.push_back(dets);
      det_set.labels.push_back(labels);
      hsv_set.detections.push_back(hsv);
      hsv_set.labels.push_back(labels);

      const bool geometry = !truth.empty() && bgr.cols == camera.intrinsics().width && bgr.rows == camera.intrinsics().height;
      if (geometry) {
        ++with_truth;
        const std::vector<int> match = match_labels(dets, labels, 0.5);
        const Eigen::Vector3d cam = camera.base_from_optical().translation();
        for (size_t i = 0; i < labels.size(); ++i) {
          if (!is_cone(labels[i].class_id) || match[i] < 0) continue;
          const double range = std::hypot(truth[i].base.x() - cam.x(), truth[i].base.y() - cam.y());
          const auto bin = std::upper_bound(edges.begin(), edges.end(), range) - edges.begin() - 1;
          if (bin < 0 || bin >= static_cast<long>(ground.size())) continue;
          const ConeRange r = ranger.range(dets[match[i]].box);
          if (r.ground_base) ground[bin].add((r.ground_base->head<2>() - truth[i].base).norm(), range);
          const Eigen::Vector3d bh = camera.base_from_optical() * r.box_height_optical;
          box_height[bin].add(Eigen::Vector2d(bh.x() - truth[i].base.x(), bh.y() - truth[i].base.y()).norm(), range);
        }
        const std::vector<TagDetection> found = tags.detect(bgr);
        for (const ObjectTruth& t : truth) {
          if (t.class_id != kBlockClass || !t.tag_facing) continue;
          const double range = t.tag_position.norm();
          // The tag's view angle: tags seen nearly edge-on are not expected.
          const double facing = t.tag_rotation.col(2).dot(t.tag_position.normalized());
          const bool expected = range <= 1.0 && facing > 0.5;
          if (expected) ++tags_expected_near;
          // Every side of a block carries its tag: the truth of the four sides, turned about the
          // cube's vertical axis (the tag frame's -y), and the detection nearest any of them.
          const Eigen::Vector3d up = -t.tag_rotation.col(1);
          const TagDetection* best = nullptr;
          Eigen::Vector3d best_pos = Eigen::Vector3d::Zero();
          Eigen::Matrix3d best_rot = Eigen::Matrix3d::Identity();
          for (int side = 0; side < 4; ++side) {
            const Eigen::Matrix3d turn = Eigen::AngleAxisd(side * M_PI / 2, up).toRotationMatrix();
            const Eigen::Vector3d pos = t.optical + turn * (t.tag_position - t.optical);
            for (const TagDetection& d : found)
              if (d.id == t.tag_id && (!best || (d.position - pos).norm() < (best->position - best_pos).norm())) {
                best = &d;
                best_pos = pos;
                best_rot = turn * t.tag_rotation;
              }
          }
          if (!best || (best->position - best_pos).norm() > 0.1) continue;
          const double pos_err = (best->position - best_pos).norm();
          const double rot_err = Eigen::AngleAxisd(best->rotation.transpose() * best_rot).angle() * 180.0 / M_PI;
          tag_pos_all.add(pos_err, range);
          tag_rot_all.push_back(rot_err);
          if (expected) {
            ++tags_found_near;
            tag_pos_near.add(pos_err, range);
            tag_rot_near.push_back(rot_err);
          }
        }
      }
      if (!pictures.empty() && written < max_pictures) {
        cv::Mat pic = bgr.clone();
        for (const Detection& l : labels) cv::rectangle(pic, l.box, cv::Scalar(0, 0, 255), 1);
        for (const Detection& d : dets) {
          cv::rectangle(pic, d.box, cv::Scalar(0, 255, 0), 1);
          cv::putText(pic, fmt::format("{} {:.2f}", kClassNames[d.class_id], d.score), d.box.tl() + cv::Point2f(0, -2),
                      cv::FONT_HERSHEY_SIMPLEX, 0.3, cv::Scalar(0, 255, 0));
        }
        cv::imwrite((fs::path(pictures) / (img_path.stem().string() + ".png")).string(), pic);
        ++written;
      }
    }
    const MapReport det = mean_average_precision(det_set, kNumClasses);
    const MapReport base = mean_average_precision(hsv_set, kNumClasses);
    std::printf("%zu images from %s\n", det_set.labels.size(), dataset.c_str());
    print_map("detector", det);
    print_map("hsv baseline", base);
    if (with_truth > 0) {
      std::printf("cone position error (detected cones, IoU >= 0.5), horizontal, by true range:\n");
      std::printf("  %-11s %6s  %-28s  %-28s\n", "range m", "n", "ground plane: median / p90 %", "box height: median / p90 %");
      for (size_t b = 0; b < ground.size(); ++b) {
        std::printf("  %4.1f-%-6.1f %6zu  %8.2f cm %5.1f%% %5.1f%%      %8.2f cm %5.1f%% %5.1f%%\n", edges[b], edges[b + 1],
                    ground[b].rel.size(), 100 * ErrorStats::median(ground[b].abs_m), 100 * ErrorStats::median(ground[b].rel),
                    100 * ErrorStats::p90(ground[b].rel), 100 * ErrorStats::median(box_height[b].abs_m),
                    100 * ErrorStats::median(box_height[b].rel), 100 * ErrorStats::p90(box_height[b].rel));
      }
      std::printf("tag pose error (tagCustom48h12, size %.1f mm): within 1 m found %d of %d facing tags; "
                  "position median %.2f cm p90 %.2f cm, rotation median %.2f deg p90 %.2f deg; all ranges n=%zu position median %.2f cm\n",
                  params.tags.tag_size * 1000, tags_found_near, tags_expected_near, 100 * ErrorStats::median(tag_pos_near.abs_m),
                  100 * ErrorStats::p90(tag_pos_near.abs_m), ErrorStats::median(tag_rot_near), ErrorStats::p90(tag_rot_near),
                  tag_pos_all.abs_m.size(), 100 * ErrorStats::median(tag_pos_all.abs_m));
    }
    std::printf("mAP50 %.4f\n", det.map50);
    return 0;
  });
}
