// The pinhole camera and cone ranging against analytic cases.
#include <gtest/gtest.h>

#include <cmath>

#include "vision/cone_ranging.hpp"
#include "vision/object_classes.hpp"
#include "vision/pinhole.hpp"

namespace botlab::vision {
namespace {

Intrinsics test_intrinsics() { return Intrinsics{640, 360, 864.5, 864.5, 334.0, 158.5}; }

TEST(Pinhole, IntrinsicsScaleWithTheImage) {
  const Intrinsics k = intrinsics_from_params(CameraParams{});
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 360);
  EXPECT_DOUBLE_EQ(k.fx, 1729.0 / 2);
  EXPECT_DOUBLE_EQ(k.cx, 668.0 / 2);
  EXPECT_DOUBLE_EQ(k.cy, 317.0 / 2);
}

TEST(Pinhole, MountComesFromTheUrdf) {
  const CameraMount m = load_camera_mount(std::string(BOTLAB_REPO_DIR) + "/urdf/mbot_classic.urdf");
  EXPECT_NEAR(m.x, 0.09, 1e-9);
  EXPECT_NEAR(m.z, 0.10, 1e-9);
  EXPECT_NEAR(m.pitch, 10.0 * M_PI / 180.0, 1e-6);
  EXPECT_THROW(parse_camera_mount("<robot name='r'><link name='base_footprint'/></robot>", "r.urdf"), CameraModelError);
  try {
    parse_camera_mount("<robot name='r'><link name='base_footprint'/></robot>", "r.urdf");
  } catch (const CameraModelError& e) {
    EXPECT_NE(std::string(e.what()).find("camera_joint"), std::string::npos);
  }
}

TEST(Pinhole, ProjectionOfALevelCamera) {
  const PinholeCamera cam(test_intrinsics(), CameraMount{0, 0, 0.1, 0, 0, 0});
  // Optical z is the base's x: a point 2 m ahead, 0.5 m to the left, at camera height.
  const Eigen::Vector3d p_base(2.0, 0.5, 0.1);
  const Eigen::Vector3d p = cam.base_from_optical().inverse() * p_base;
  EXPECT_NEAR(p.z(), 2.0, 1e-12);
  EXPECT_NEAR(p.x(), -0.5, 1e-12);  // left is -x in the optical frame
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  const auto uv = cam.project(p);
  ASSERT_TRUE(uv);
  EXPECT_NEAR(uv->x(), 334.0 - 864.5 * 0.25, 1e-9);
  EXPECT_NEAR(uv->y(), 158.5, 1e-9);
  EXPECT_FALSE(cam.project(Eigen::Vector3d(0, 0, -1)));
}

TEST(Pinhole, FloorPointOfATiltedCamera) {
  const double h = 0.1, tilt = 10.0 * M_PI / 180.0;
  const PinholeCamera cam(test_intrinsics(), CameraMount{0.09, 0, h, 0, tilt, 0});
  // The principal ray meets the floor h / tan(tilt) ahead of the camera.
  const auto p = cam.floor_point(334.0, 158.5);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 0.09 + h / std::tan(tilt), 1e-9);
  EXPECT_NEAR(p->y(), 0.0, 1e-9);
  EXPECT_NEAR(p->z(), 0.0, 1e-12);
  // A row v below the centre looks down tilt + atan((v - cy) / fy).
  const double v = 300.0;
  const auto q = cam.floor_point(334.0, v);
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->x(), 0.09 + h / std::tan(tilt + std::atan((v - 158.5) / 864.5)), 1e-9);
  // At and above the horizon there is no floor point.
  EXPECT_FALSE(cam.floor_point(334.0, 158.5 - 864.5 * std::tan(tilt)));
  EXPECT_FALSE(cam.floor_point(334.0, 0.0));
  // Round trip: project a floor point and intersect again.
  const Eigen::Vector3d f(0.9, -0.3, 0.0);
  const auto uv = cam.project(cam.base_from_optical().inverse() * f);
  ASSERT_TRUE(uv);
  const auto back = cam.floor_point(uv->x(), uv->y());
  ASSERT_TRUE(back);
  EXPECT_NEAR((*back - f).norm(), 0.0, 1e-9);
}

// The box of a cone at (x, y) as the camera sees it: the bounds of its projected silhouette.
cv::Rect2f cone_box(const PinholeCamera& cam, double x, double y) {
  double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
  auto add = [&](const Eigen::Vector3d& p_base) {
    const auto uv = cam.project(cam.base_from_optical().inverse() * p_base);
    u0 = std::min(u0, uv->x()), u1 = std::max(u1, uv->x()), v0 = std::min(v0, uv->y()), v1 = std::max(v1, uv->y());
  };
  add(Eigen::Vector3d(x, y, kConeHeight));
  for (int i = 0; i < 720; ++i) {
    const double a = i * M_PI / 360;
    add(Eigen::Vector3d(x + kConeBaseRadius * std::cos(a), y + kConeBaseRadius * std::sin(a), 0.0));
  }
  return cv::Rect2f(static_cast<float>(u0), static_cast<float>(v0), static_cast<float>(u1 - u0), static_cast<float>(v1 - v0));
}

TEST(ConeRanging, GroundPlaneFindsTheConeAxis) {
  const PinholeCamera cam(test_intrinsics(), CameraMount{0.09, 0, 0.1, 0, 10.0 * M_PI / 180.0, 0});
  const ConeRanger ranger(cam);
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0.5, 0.0}, {1.0, 0.1}, {1.5, -0.2}, {2.0, 0.25}}) {
    const ConeRange r = ranger.range(cone_box(cam, x, y));
    ASSERT_TRUE(r.ground_base) << x;
    const double range = std::hypot(x - 0.09, y);
    // Exact geometry up to the base circle's nearest point lying off the central ray: < 1 % of range.
    EXPECT_LT((r.ground_base->head<2>() - Eigen::Vector2d(x, y)).norm(), 0.01 * range) << x << " " << y;
    ASSERT_TRUE(r.ground_optical);
    EXPECT_NEAR((cam.base_from_optical() * *r.ground_optical - *r.ground_base).norm(), 0.0, 1e-9);
  }
}

TEST(ConeRanging, BoxHeightRuleOnALevelCamera) {
  // z = fy * 80 mm / box height, the upstream rule: for a level camera looking at the cone's
  // mid-height it is close to the true forward distance to the cone's front.
  const PinholeCamera cam(test_intrinsics(), CameraMount{0, 0, kConeHeight / 2, 0, 0, 0});
  const ConeRanger ranger(cam);
  const cv::Rect2f box(300.0f, 100.0f, 20.0f, static_cast<float>(864.5 * kConeHeight / 1.5));
  const ConeRange r = ranger.range(box);
  EXPECT_NEAR(r.box_height_optical.z(), 1.5, 1e-5);
  EXPECT_NEAR(r.box_height_optical.x(), (310.0 - 334.0) * 1.5 / 864.5, 1e-5);
}

}  // namespace
}  // namespace botlab::vision
