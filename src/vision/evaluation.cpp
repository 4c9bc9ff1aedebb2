#include "vision/evaluation.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace botlab::vision {

std::vector<Detection> parse_yolo_labels(const std::string& text, int width, int height, const std::string& where) {
  std::vector<Detection> out;
  std::istringstream lines(text);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    ++n;
    std::istringstream in(line);
    int c = 0;
    double cx = 0, cy = 0, w = 0, h = 0;
    if (!(in >> c)) continue;  // blank line
    if (!(in >> cx >> cy >> w >> h) || c < 0 || w < 0 || h < 0)
      throw std::runtime_error(where + ":" + std::to_string(n) + ": expected 'class cx cy w h'");
    out.push_back(Detection{c, 1.0f,
                            cv::Rect2f(static_cast<float>((cx - 0.5 * w) * width), static_cast<float>((cy - 0.5 * h) * height),
                                       static_cast<float>(w * width), static_cast<float>(h * height))});
  }
  return out;
}

std::vector<ObjectTruth> parse_truth(const std::string& text, const std::string& where) {
  std::vector<ObjectTruth> out;
  std::istringstream lines(text);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    ++n;
    std::istringstream in(line);
    ObjectTruth t;
    int facing = 0;
    if (!(in >> t.class_id)) continue;
    if (!(in >> t.tag_id >> t.optical.x() >> t.optical.y() >> t.optical.z() >> t.base.x() >> t.base.y() >> facing))
      throw std::runtime_error(where + ":" + std::to_string(n) + ": malformed truth line");
    for (int i = 0; i < 3; ++i) in >> t.tag_position[i];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) in >> t.tag_rotation(r, c);
    if (!in) throw std::runtime_error(where + ":" + std::to_string(n) + ": malformed truth line");
    t.tag_facing = facing != 0;
    out.push_back(t);
  }
  return out;
}

std::optional<double> average_precision(const EvalSet& set, int class_id, double thr) {
  struct Scored {
    float score;
    bool tp;
  };
  std::vector<Scored> all;
  int n_labels = 0;
  for (size_t i = 0; i < set.labels.size(); ++i) {
    std::vector<const Detection*> dets;
    for (const Detection& d : set.detections[i])
      if (d.class_id == class_id) dets.push_back(&d);
    std::stable_sort(dets.begin(), dets.end(), [](auto* a, auto* b) { return a->score > b->score; });
    std::vector<const Detection*> gts;
    for (const Detection& g : set.labels[i])
      if (g.class_id == class_id) gts.push_back(&g);
    n_labels += static_cast<int>(gts.size());
    std::vector<bool> used(gts.size(), false);
    for (const Detection* d : dets) {
      int best = -1;
      double best_iou = thr;
      for (size_t g = 0; g < gts.size(); ++g) {
        if (used[g]) continue;
        const double o = iou(d->box, gts[g]->box);
        if (o >= best_iou) {
          best_iou = o;
          best = static_cast<int>(g);
        }
      }
      if (best >= 0) used[best] = true;
      all.push_back(Scored{d->score, best >= 0});
    }
  }
  if (n_labels == 0) return std::nullopt;
  std::stable_sort(all.begin(), all.end(), [](const Scored& a, const Scored& b) { return a.score > b.score; });
  std::vector<double> precision, recall;
  int tp = 0, fp = 0;
  for (const Scored& s : all) {
    (s.tp ? tp : fp)++;
    precision.push_back(static_cast<double>(tp) / (tp + fp));
    recall.push_back(static_cast<double>(tp) / n_labels);
  }
  for (int i = static_cast<int>(precision.size()) - 2; i >= 0; --i) precision[i] = std::max(precision[i], precision[i + 1]);
  double ap = 0.0;
  for (int k = 0; k <= 100; ++k) {
    const double r = k / 100.0;
    const auto it = std::lower_bound(recall.begin(), recall.end(), r);
    if (it != recall.end()) ap += precision[static_cast<size_t>(it - recall.begin())];
  }
  return ap / 101.0;
}

MapReport mean_average_precision(const EvalSet& set, int num_classes) {
  MapReport r;
  for (int c = 0; c < num_classes; ++c) {
    const auto ap = average_precision(set, c, 0.5);
    if (!ap) continue;
    r.ap50[c] = *ap;
    double sum = 0.0;
    for (int k = 0; k < 10; ++k) sum += average_precision(set, c, 0.5 + 0.05 * k).value_or(0.0);
    r.ap50_95[c] = sum / 10.0;
  }
  for (const auto& [c, v] : r.ap50) r.map50 += v / static_cast<double>(r.ap50.size());
  for (const auto& [c, v] : r.ap50_95) r.map50_95 += v / static_cast<double>(r.ap50_95.size());
  return r;
}

std::vector<int> match_labels(const std::vector<Detection>& detections, const std::vector<Detection>& labels, double thr) {
  std::vector<int> match(labels.size(), -1);
  std::vector<size_t> order(detections.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return detections[a].score > detections[b].score; });
  for (size_t di : order) {
    int best = -1;
    double best_iou = thr;
    for (size_t g = 0; g < labels.size(); ++g) {
      if (match[g] >= 0 || labels[g].class_id != detections[di].class_id) continue;
      const double o = iou(detections[di].box, labels[g].box);
      if (o >= best_iou) {
        best_iou = o;
        best = static_cast<int>(g);
      }
    }
    if (best >= 0) match[best] = static_cast<int>(di);
  }
  return match;
}

}  // namespace botlab::vision
