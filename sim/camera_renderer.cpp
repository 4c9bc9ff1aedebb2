#include "sim/camera_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>

#include <apriltag/apriltag.h>
#include <apriltag/tagCustom48h12.h>
#include <opencv2/imgproc.hpp>

#include "vision/object_classes.hpp"

namespace botlab::sim {

namespace {

constexpr double kNear = 0.02;  // m, near clipping plane
constexpr int kShift = 4;       // sub-pixel bits of the polygon fills
constexpr uint16_t kWallId = 0xFFFF;

struct Face {
  std::vector<Eigen::Vector3d> world;  // convex, world frame
  Eigen::Vector3d normal;              // outward, world frame
  cv::Vec3d colour;                    // BGR 0..255 before shading
  uint16_t id = 0;                     // 1 + object index, kWallId, 0 for the floor
  int tag_id = -1;                     // textured with this tag
  double depth = 0.0;
  bool two_sided = false;
};

// BGR base colours of the five cones.
const std::array<cv::Vec3d, 5> kConeColours = {
    cv::Vec3d(200, 90, 20), cv::Vec3d(60, 170, 40), cv::Vec3d(170, 110, 240), cv::Vec3d(40, 40, 210),
    cv::Vec3d(30, 210, 230)};

cv::Mat tag_texture(int tag_id) {
  static std::map<int, cv::Mat> cache;
  if (auto it = cache.find(tag_id); it != cache.end()) return it->second;
  std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)> fam(tagCustom48h12_create(), tagCustom48h12_destroy);
  image_u8_t* im = apriltag_to_image(fam.get(), tag_id % static_cast<int>(fam->ncodes));
  cv::Mat small(im->height, im->width, CV_8U);
  for (int r = 0; r < im->height; ++r)
    for (int c = 0; c < im->width; ++c) small.at<uint8_t>(r, c) = im->buf[r * im->stride + c];
  // libapriltag does not export image_u8_destroy; this is what it does.
  std::free(im->buf);
  std::free(im);
  cv::Mat big;
  cv::resize(small, big, cv::Size(small.cols * 16, small.rows * 16), 0, 0, cv::INTER_NEAREST);
  // Tag print on white card: black is not fully black.
  big.convertTo(big, CV_8U, 215.0 / 255.0, 25.0);
  cache[tag_id] = big;
  return big;
}

}  // namespace

CameraRenderer::CameraRenderer(vision::PinholeCamera camera, RendererOptions options)
    : camera_(std::move(camera)), options_(options) {}

RenderedFrame CameraRenderer::render(const World& world, const SceneObjects& objects, const Pose2D& robot,
                                     const RenderConditions& cond) const {
  const vision::Intrinsics& k = camera_.intrinsics();
  cv::RNG rng(cond.seed);
  // world -> optical
  Eigen::Isometry3d base_from_world = Eigen::Isometry3d::Identity();
  base_from_world.linear() = Eigen::AngleAxisd(-robot.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  base_from_world.translation() = base_from_world.linear() * Eigen::Vector3d(-robot.x, -robot.y, 0.0);
  const Eigen::Isometry3d optical_from_base = camera_.base_from_optical().inverse();
  const Eigen::Isometry3d optical_from_world = optical_from_base * base_from_world;
  const Eigen::Vector3d cam_world = optical_from_world.inverse().translation();
  const Eigen::Vector3d light(std::cos(cond.light_elevation) * std::cos(cond.light_azimuth),
                              std::cos(cond.light_elevation) * std::sin(cond.light_azimuth), std::sin(cond.light_elevation));
  auto shade = [&](const Eigen::Vector3d& n) {
    return cond.brightness * (cond.ambient + (1.0 - cond.ambient) * std::max(0.0, n.dot(light)));
  };
  auto jitter = [&](cv::Vec3d c) {
    for (int i = 0; i < 3; ++i) c[i] = std::clamp(c[i] * (1.0 + rng.uniform(-cond.colour_jitter, cond.colour_jitter)), 0.0, 255.0);
    return c;
  };

  std::vector<Face> faces;
  // Walls, in chunks, two-sided.
  for (const Segment& s : world.segments()) {
    const Eigen::Vector3d a(s.a.x, s.a.y, 0.0), b(s.b.x, s.b.y, 0.0);
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / options_.wall_chunk)));
    Eigen::Vector3d normal(-(b - a).y(), (b - a).x(), 0.0);
    normal.normalize();
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p0 = a + (b - a) * (double(i) / n), p1 = a + (b - a) * (double(i + 1) / n);
      const Eigen::Vector3d up(0, 0, options_.wall_height);
      Face f;
      f.world = {p0, p1, p1 + up, p0 + up};
      f.normal = normal;
      f.colour = cv::Vec3d(205, 215, 220);
      f.id = kWallId;
      f.two_sided = true;
      faces.push_back(std::move(f));
    }
  }
  // Cones: a fan of facets from the apex.
  constexpr int kFacets = 24;
  uint16_t next_id = 1;
  for (const Cone& c : objects.cones) {
    const cv::Vec3d colour = jitter(kConeColours[c.class_id]);
    const Eigen::Vector3d apex(c.x, c.y, vision::kConeHeight);
    for (int i = 0; i < kFacets; ++i) {
      const double a0 = 2 * M_PI * i / kFacets, a1 = 2 * M_PI * (i + 1) / kFacets;
      const Eigen::Vector3d b0(c.x + vision::kConeBaseRadius * std::cos(a0), c.y + vision::kConeBaseRadius * std::sin(a0), 0);
      const Eigen::Vector3d b1(c.x + vision::kConeBaseRadius * std::cos(a1), c.y + vision::kConeBaseRadius * std::sin(a1), 0);
      Face f;
      f.world = {apex, b0, b1};
      f.normal = (b0 - apex).cross(b1 - apex).normalized();
      if (f.normal.dot(Eigen::Vector3d(std::cos(a0), std::sin(a0), 0)) < 0) f.normal = -f.normal;
      f.colour = colour;
      f.id = next_id;
      faces.push_back(std::move(f));
    }
    ++next_id;
  }
  // Blocks: four tag faces and a white top.
  const double h = 0.5 * vision::kBlockSize;
  for (const Block& b : objects.blocks) {
    const Eigen::Vector3d centre(b.x, b.y, h);
    const Eigen::Vector3d z(0, 0, 1);
    for (int side = 0; side < 4; ++side) {
      const double a = b.yaw + side * M_PI / 2;
      const Eigen::Vector3d n(std::cos(a), std::sin(a), 0);
      const Eigen::Vector3d r = z.cross(n);  // the viewer's right, facing the side
      const Eigen::Vector3d c = centre + n * h;
      Face f;
      f.world = {c - r * h + z * h, c + r * h + z * h, c + r * h - z * h, c - r * h - z * h};  // TL TR BR BL
      f.normal = n;
      f.colour = cv::Vec3d(255, 255, 255);
      f.id = next_id;
      f.tag_id = b.tag_id;
      faces.push_back(std::move(f));
    }
    Face top;
    const Eigen::Vector3d ex(std::cos(b.yaw) * h, std::sin(b.yaw) * h, 0), ey(-std::sin(b.yaw) * h, std::cos(b.yaw) * h, 0);
    const Eigen::Vector3d tc = centre + z * h;
    top.world = {tc + ex + ey, tc - ex + ey, tc - ex - ey, tc + ex - ey};
    top.normal = z;
    top.colour = cv::Vec3d(230, 235, 235);
    top.id = next_id;
    faces.push_back(std::move(top));
    ++next_id;
  }

  // Cull back faces, sort far to near.
  std::vector<Face> visible;
  for (Face& f : faces) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& p : f.world) centroid += p;
    centroid /= static_cast<double>(f.world.size());
    const Eigen::Vector3d to_cam = cam_world - centroid;
    if (f.two_sided) {
      if (f.normal.dot(to_cam) < 0) f.normal = -f.normal;
    } else if (f.normal.dot(to_cam) <= 0) {
      continue;
    }
    f.depth = to_cam.norm();
    visible.push_back(std::move(f));
  }
  std::stable_sort(visible.begin(), visible.end(), [](const Face& a, const Face& b) { return a.depth > b.depth; });

  cv::Mat img(k.height, k.width, CV_8UC3);
  cv::Mat ids(k.height, k.width, CV_16U, cv::Scalar(0));
  // Background (above the walls) and the floor.
  img.setTo(cv::Scalar(150, 150, 145) * cond.brightness);
  {
    const double big = 30.0;
    Face floor;
    floor.world = {cam_world + Eigen::Vector3d(-big, -big, -cam_world.z()), cam_world + Eigen::Vector3d(big, -big, -cam_world.z()),
                   cam_world + Eigen::Vector3d(big, big, -cam_world.z()), cam_world + Eigen::Vector3d(-big, big, -cam_world.z())};
    floor.normal = Eigen::Vector3d::UnitZ();
    floor.colour = cv::Vec3d(95, 120, 140);  // a wooden floor
    visible.insert(visible.begin(), floor);
  }

  for (const Face& f : visible) {
    // To optical, clip against the near plane (Sutherland-Hodgman on one plane).
    std::vector<Eigen::Vector3d> in;
    for (const auto& p : f.world) in.push_back(optical_from_world * p);
    std::vector<Eigen::Vector3d> out;
    for (size_t i = 0; i < in.size(); ++i) {
      const Eigen::Vector3d& p = in[i];
      const Eigen::Vector3d& q = in[(i + 1) % in.size()];
      const bool pin = p.z() >= kNear, qin = q.z() >= kNear;
      if (pin) out.push_back(p);
      if (pin != qin) out.push_back(p + (q - p) * ((kNear - p.z()) / (q.z() - p.z())));
    }
    if (out.size() < 3) continue;
    std::vector<cv::Point> px;
    std::vector<cv::Point2f> pxf;
    for (const auto& p : out) {
      const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
      const double lim = 1e5;
      px.emplace_back(static_cast<int>(std::lround(std::clamp(u, -lim, lim) * (1 << kShift))),
                      static_cast<int>(std::lround(std::clamp(v, -lim, lim) * (1 << kShift))));
      pxf.emplace_back(static_cast<float>(u), static_cast<float>(v));
    }
    const double s = shade(f.normal);
    if (f.tag_id >= 0 && out.size() == 4 && in.size() == 4 && std::all_of(in.begin(), in.end(), [](auto& p) { return p.z() >= kNear; })) {
      cv::Rect roi = cv::boundingRect(pxf) & cv::Rect(0, 0, k.width, k.height);
      if (roi.area() <= 0) continue;
      const cv::Mat tex = tag_texture(f.tag_id);
      const std::array<cv::Point2f, 4> src = {cv::Point2f(0, 0), cv::Point2f(tex.cols, 0), cv::Point2f(tex.cols, tex.rows),
                                              cv::Point2f(0, tex.rows)};
      std::array<cv::Point2f, 4> dst;
      for (int i = 0; i < 4; ++i) dst[i] = pxf[i] - cv::Point2f(static_cast<float>(roi.x), static_cast<float>(roi.y));
      const cv::Mat H = cv::getPerspectiveTransform(src.data(), dst.data());
      cv::Mat warped;
      cv::warpPerspective(tex, warped, H, roi.size(), cv::INTER_AREA, cv::BORDER_REPLICATE);
      cv::Mat mask(roi.size(), CV_8U, cv::Scalar(0));
      std::vector<cv::Point> local;
      for (const auto& p : px) local.emplace_back(p.x - (roi.x << kShift), p.y - (roi.y << kShift));
      cv::fillConvexPoly(mask, local, cv::Scalar(255), cv::LINE_8, kShift);
      cv::Mat warped_bgr;
      cv::cvtColor(warped, warped_bgr, cv::COLOR_GRAY2BGR);
      warped_bgr.convertTo(warped_bgr, CV_8UC3, std::min(s, 1.5));
      warped_bgr.copyTo(img(roi), mask);
      ids(roi).setTo(cv::Scalar(f.id), mask);
      continue;
    }
    const cv::Scalar colour(std::min(255.0, f.colour[0] * s), std::min(255.0, f.colour[1] * s), std::min(255.0, f.colour[2] * s));
    cv::fillConvexPoly(img, px, colour, cv::LINE_AA, kShift);
    cv::fillConvexPoly(ids, px, cv::Scalar(f.id), cv::LINE_8, kShift);
  }

  // Ground truth from the id buffer.
  RenderedFrame frame;
  const int n_objects = static_cast<int>(objects.size());
  std::vector<int> min_u(n_objects, k.width), min_v(n_objects, k.height), max_u(n_objects, -1), max_v(n_objects, -1),
      count(n_objects, 0);
  for (int v = 0; v < k.height; ++v) {
    const uint16_t* row = ids.ptr<uint16_t>(v);
    for (int u = 0; u < k.width; ++u) {
      const int id = row[u];
      if (id == 0 || id == kWallId) continue;
      const int i = id - 1;
      min_u[i] = std::min(min_u[i], u);
      max_u[i] = std::max(max_u[i], u);
      min_v[i] = std::min(min_v[i], v);
      max_v[i] = std::max(max_v[i], v);
      ++count[i];
    }
  }
  for (int i = 0; i < n_objects; ++i) {
    if (count[i] < options_.min_visible_pixels) continue;
    TruthObject t;
    Eigen::Vector3d pos_world;
    if (i < static_cast<int>(objects.cones.size())) {
      t.class_id = objects.cones[i].class_id;
      pos_world = Eigen::Vector3d(objects.cones[i].x, objects.cones[i].y, 0.0);
    } else {
      const Block& b = objects.blocks[i - objects.cones.size()];
      t.class_id = vision::kBlockClass;
      t.tag_id = b.tag_id;
      pos_world = Eigen::Vector3d(b.x, b.y, h);
      double best = 0.0;
      for (int side = 0; side < 4; ++side) {
        const double a = b.yaw + side * M_PI / 2;
        const Eigen::Vector3d n(std::cos(a), std::sin(a), 0);
        const Eigen::Vector3d c = pos_world + n * h;
        const double facing = n.dot((cam_world - c).normalized());
        if (facing > best) {
          best = facing;
          t.tag_facing = true;
          Eigen::Matrix3d r_world;
          r_world.col(0) = Eigen::Vector3d::UnitZ().cross(n);
          r_world.col(1) = -Eigen::Vector3d::UnitZ();
          r_world.col(2) = -n;
          t.tag_position_optical = optical_from_world * c;
          t.tag_rotation_optical = optical_from_world.linear() * r_world;
        }
      }
    }
    t.box = cv::Rect2d(min_u[i], min_v[i], max_u[i] - min_u[i] + 1, max_v[i] - min_v[i] + 1);
    t.visible_pixels = count[i];
    t.position_optical = optical_from_world * pos_world;
    t.position_base = base_from_world * pos_world;
    frame.objects.push_back(t);
  }

  // Lighting gradient, motion blur, noise.
  if (cond.gradient != 0.0) {
    cv::Mat gain(k.height, k.width, CV_32F);
    const double gx = std::cos(cond.gradient_angle), gy = std::sin(cond.gradient_angle);
    for (int v = 0; v < k.height; ++v)
      for (int u = 0; u < k.width; ++u)
        gain.at<float>(v, u) = static_cast<float>(
            1.0 + cond.gradient * ((u - 0.5 * k.width) * gx + (v - 0.5 * k.height) * gy) / (0.5 * k.width));
    cv::Mat f;
    img.convertTo(f, CV_32FC3);
    cv::Mat gain3;
    cv::merge(std::vector<cv::Mat>{gain, gain, gain}, gain3);
    cv::multiply(f, gain3, f);
    f.convertTo(img, CV_8UC3);
  }
  // Rotation sweeps the image sideways by fx * omega * exposure pixels; forward motion smears
  // mostly the lower image (the near floor), approximated by a small vertical component.
  const double blur_u = k.fx * std::abs(cond.angular_speed) * cond.exposure;
  const double blur_v = k.fy * std::abs(cond.linear_speed) * cond.exposure * 0.5;
  const int len = static_cast<int>(std::lround(std::hypot(blur_u, blur_v)));
  if (len >= 2) {
    cv::Mat kernel(len | 1, len | 1, CV_32F, cv::Scalar(0));
    const double a = std::atan2(blur_v, blur_u);
    const cv::Point2d c(0.5 * (kernel.cols - 1), 0.5 * (kernel.rows - 1));
    cv::line(kernel, c - 0.5 * len * cv::Point2d(std::cos(a), std::sin(a)), c + 0.5 * len * cv::Point2d(std::cos(a), std::sin(a)),
             cv::Scalar(1.0));
    kernel /= cv::sum(kernel)[0];
    cv::filter2D(img, img, -1, kernel);
  }
  if (cond.noise_sigma > 0.0) {
    cv::Mat noise(img.size(), CV_16SC3);
    rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(cond.noise_sigma));
    cv::Mat sum;
    img.convertTo(sum, CV_16SC3);
    sum += noise;
    sum.convertTo(img, CV_8UC3);
  }
  frame.bgr = img;
  return frame;
}

}  // namespace botlab::sim
