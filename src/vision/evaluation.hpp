#pragma once
// Scoring detections against labels: YOLO-format datasets (images/, labels/ "class cx cy w h"
// normalised, classes.txt, optionally truth/ from sim_camera_dataset), average precision per
// class (COCO's 101-point interpolation) at one IoU threshold, and mAP over 0.5:0.95.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vision/detection.hpp"

namespace botlab::vision {

struct LabelledImage {
  std::string image_path;
  std::vector<Detection> labels;  // score 1, boxes in pixels of the image's size
};

/// The truth line of one labelled object (sim/camera_dataset.hpp's truth_lines).
struct ObjectTruth {
  int class_id = 0;
  int tag_id = -1;
  Eigen::Vector3d optical = Eigen::Vector3d::Zero();
  Eigen::Vector2d base = Eigen::Vector2d::Zero();
  bool tag_facing = false;
  Eigen::Vector3d tag_position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d tag_rotation = Eigen::Matrix3d::Identity();
};

/// Parses label text for an image of width x height. Throws std::runtime_error("where: problem").
std::vector<Detection> parse_yolo_labels(const std::string& text, int width, int height, const std::string& where = "<labels>");
std::vector<ObjectTruth> parse_truth(const std::string& text, const std::string& where = "<truth>");

/// Per-image detections and labels, in the same order.
struct EvalSet {
  std::vector<std::vector<Detection>> detections;
  std::vector<std::vector<Detection>> labels;
};

/// AP of one class at `iou_threshold` (nullopt if the class has no labels).
std::optional<double> average_precision(const EvalSet& set, int class_id, double iou_threshold);

struct MapReport {
  std::map<int, double> ap50;      // class -> AP@0.5
  std::map<int, double> ap50_95;   // class -> AP@0.5:0.95
  double map50 = 0.0;
  double map50_95 = 0.0;
};
/// Over the classes that have labels.
MapReport mean_average_precision(const EvalSet& set, int num_classes);

/// For each label, the index of the best same-class detection with IoU >= threshold (greedy by score).
std::vector<int> match_labels(const std::vector<Detection>& detections, const std::vector<Detection>& labels, double iou_threshold);

}  // namespace botlab::vision
