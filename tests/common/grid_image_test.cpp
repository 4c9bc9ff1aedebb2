#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "common/grid_image.hpp"

using namespace botlab;

TEST(GridImage, RendersCellsWithYUp) {
  OccupancyGrid g(4, 3, 0.1, 0.0, 0.0);
  g(0, 0) = 127;    // occupied, bottom-left
  g(3, 2) = -128;   // free, top-right
  viz::GridImage img(g, 2);
  ASSERT_EQ(img.image().cols, 8);
  ASSERT_EQ(img.image().rows, 6);
  EXPECT_EQ(img.image().at<cv::Vec3b>(5, 0)[0], 0);    // bottom-left pixel is black
  EXPECT_EQ(img.image().at<cv::Vec3b>(0, 7)[0], 255);  // top-right pixel is white
  EXPECT_EQ(img.image().at<cv::Vec3b>(0, 0)[0], 160);  // unknown is grey
  const auto path = (std::filesystem::temp_directory_path() / "botlab_grid.png").string();
  img.draw_path({{0.05, 0.05}, {0.35, 0.25}}, viz::kRed);
  img.draw_pose({0.2, 0.1, 0.0}, viz::kBlue);
  img.save(path);
  const cv::Mat back = cv::imread(path);
  EXPECT_EQ(back.cols, 8);
  EXPECT_THROW(img.save("/nonexistent/dir/x.png"), std::runtime_error);
}

TEST(LinePlot, WritesAPicture) {
  viz::LinePlot plot("speed", "t (s)", "v (m/s)");
  plot.add_series("v", {0, 1, 2, 3}, {0, 0.2, 0.25, 0.25}, viz::kBlue);
  plot.add_series("nan-tolerant", {0, 1}, {std::nan(""), 1}, viz::kRed);
  const auto path = (std::filesystem::temp_directory_path() / "botlab_plot.png").string();
  plot.save(path, 400, 300);
  const cv::Mat back = cv::imread(path);
  EXPECT_EQ(back.cols, 400);
  EXPECT_EQ(back.rows, 300);
}
