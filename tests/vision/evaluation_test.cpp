// Box arithmetic, non-maximum suppression, average precision, label parsing, frame decoding.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "vision/evaluation.hpp"
#include "vision/frame_codec.hpp"

namespace botlab::vision {
namespace {

Detection det(int c, float s, float x, float y, float w = 10, float h = 20) { return Detection{c, s, cv::Rect2f(x, y, w, h)}; }

TEST(Detection, IouAndNms) {
  EXPECT_DOUBLE_EQ(iou(cv::Rect2f(0, 0, 10, 10), cv::Rect2f(0, 0, 10, 10)), 1.0);
  EXPECT_NEAR(iou(cv::Rect2f(0, 0, 10, 10), cv::Rect2f(5, 0, 10, 10)), 50.0 / 150.0, 1e-9);
  EXPECT_DOUBLE_EQ(iou(cv::Rect2f(0, 0, 10, 10), cv::Rect2f(20, 0, 10, 10)), 0.0);
  const auto kept = non_max_suppression({det(0, 0.5f, 1, 0), det(0, 0.9f, 0, 0), det(1, 0.8f, 0, 0), det(0, 0.7f, 50, 0)}, 0.45);
  ASSERT_EQ(kept.size(), 3u);  // the 0.5 box overlaps the 0.9 box of its class; class 1 is kept
  EXPECT_FLOAT_EQ(kept[0].score, 0.9f);
  EXPECT_EQ(kept[1].class_id, 1);
  EXPECT_FLOAT_EQ(kept[2].score, 0.7f);
}

TEST(Evaluation, AveragePrecision) {
  EvalSet set;
  set.labels = {{det(0, 1, 0, 0), det(0, 1, 100, 0)}, {det(0, 1, 0, 0), det(1, 1, 50, 50)}};
  // All found, one false positive with the lowest score: AP stays 1.
  set.detections = {{det(0, 0.9f, 1, 0), det(0, 0.8f, 100, 1), det(0, 0.1f, 300, 0)}, {det(0, 0.7f, 0, 0)}};
  EXPECT_NEAR(*average_precision(set, 0, 0.5), 1.0, 1e-9);
  EXPECT_NEAR(*average_precision(set, 1, 0.5), 0.0, 1e-9);  // class 1 missed
  EXPECT_FALSE(average_precision(set, 2, 0.5));             // no labels
  // Two of the three labels found, at precision 1: AP = 67 of 101 recall points (0 .. 0.66).
  set.detections = {{det(0, 0.9f, 0, 0)}, {det(0, 0.8f, 0, 0)}};
  EXPECT_NEAR(*average_precision(set, 0, 0.5), 67.0 / 101.0, 1e-9);
  // A box shifted by 3 px of 10 (IoU 7/13) counts at 0.5, not at 0.75.
  set.detections = {{det(0, 0.9f, 3, 0), det(0, 0.9f, 103, 0)}, {det(0, 0.9f, 3, 0)}};
  EXPECT_NEAR(*average_precision(set, 0, 0.5), 1.0, 1e-9);
  EXPECT_NEAR(*average_precision(set, 0, 0.75), 0.0, 1e-9);
  const MapReport r = mean_average_precision(set, 6);
  EXPECT_EQ(r.ap50.size(), 2u);
  EXPECT_NEAR(r.map50, 0.5, 1e-9);
  EXPECT_LT(r.map50_95, r.map50);
}

TEST(Evaluation, YoloLabels) {
  const auto l = parse_yolo_labels("3 0.5 0.5 0.1 0.2\n\n5 0.25 0.75 0.5 0.5\n", 640, 360);
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].class_id, 3);
  EXPECT_NEAR(l[0].box.x, 288.0, 1e-3);
  EXPECT_NEAR(l[0].box.height, 72.0, 1e-3);
  EXPECT_NEAR(l[1].box.y, 180.0, 1e-3);
  try {
    parse_yolo_labels("1 0.5 0.5\n", 640, 360, "x.txt");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x.txt:1"), std::string::npos);
  }
}

TEST(FrameCodec, RoundTripAndBadFrames) {
  cv::Mat img(360, 640, CV_8UC3, cv::Scalar(10, 200, 30));
  const Intrinsics k{640, 360, 864.5, 864.5, 334, 158.5};
  botlab_msgs::camera_frame_t msg = encode_frame(img, k, 42, 90);
  EXPECT_EQ(msg.num_bytes, static_cast<int32_t>(msg.data.size()));
  const cv::Mat back = decode_frame(msg);
  EXPECT_LT(cv::norm(back, img, cv::NORM_INF), 8.0);
  auto message_of = [](const botlab_msgs::camera_frame_t& m) {
    try {
      decode_frame(m);
    } catch (const FrameError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  botlab_msgs::camera_frame_t corrupt = msg;
  corrupt.data.resize(40);
  EXPECT_NE(message_of(corrupt).find("not a valid JPEG"), std::string::npos);
  botlab_msgs::camera_frame_t wrong = msg;
  wrong.width = 320;
  EXPECT_NE(message_of(wrong).find("but the message says 320x360"), std::string::npos);
  botlab_msgs::camera_frame_t png = msg;
  png.encoding = "png";
  EXPECT_NE(message_of(png).find("not supported"), std::string::npos);
}

}  // namespace
}  // namespace botlab::vision
