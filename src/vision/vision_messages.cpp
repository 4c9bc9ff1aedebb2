#include "vision/vision_messages.hpp"

#include "vision/object_classes.hpp"

namespace botlab::vision {

namespace {
mbot_lcm_msgs::pose3D_t pose_mm(int64_t utime, const Eigen::Vector3d& p, const Eigen::Matrix3d& r) {
  mbot_lcm_msgs::pose3D_t pose{};
  pose.utime = utime;
  pose.x = static_cast<float>(p.x() * 1000.0);
  pose.y = static_cast<float>(p.y() * 1000.0);
  pose.z = static_cast<float>(p.z() * 1000.0);
  const auto rpy = rpy_of(r);
  const auto q = quaternion_of(r);
  for (int i = 0; i < 3; ++i) pose.angles_rpy[i] = static_cast<float>(rpy[i]);
  for (int i = 0; i < 4; ++i) pose.angles_quat[i] = static_cast<float>(q[i]);
  return pose;
}
}  // namespace

mbot_lcm_msgs::mbot_cone_array_t to_cone_array(const VisionResult& result, int64_t utime) {
  mbot_lcm_msgs::mbot_cone_array_t msg;
  msg.utime = utime;
  for (const ConeResult& c : result.cones) {
    mbot_lcm_msgs::mbot_cone_t cone;
    cone.name = kClassNames[c.detection.class_id];
    // The ground-plane estimate where there is one (below the horizon), else the box height.
    const Eigen::Vector3d p = c.range.ground_optical.value_or(c.range.box_height_optical);
    cone.pose = pose_mm(utime, p, Eigen::Matrix3d::Identity());
    msg.detections.push_back(cone);
  }
  msg.array_size = static_cast<int32_t>(msg.detections.size());
  return msg;
}

mbot_lcm_msgs::mbot_apriltag_array_t to_apriltag_array(const VisionResult& result, int64_t utime) {
  mbot_lcm_msgs::mbot_apriltag_array_t msg;
  msg.utime = utime;
  for (const TagDetection& t : result.tags) {
    mbot_lcm_msgs::mbot_apriltag_t tag;
    tag.tag_id = t.id;
    tag.pose = pose_mm(utime, t.position, t.rotation);
    msg.detections.push_back(tag);
  }
  msg.array_size = static_cast<int32_t>(msg.detections.size());
  return msg;
}

botlab_msgs::vision_cone_array_t to_vision_cones(const VisionResult& result, int64_t utime) {
  botlab_msgs::vision_cone_array_t msg;
  msg.utime = utime;
  for (const ConeResult& c : result.cones) {
    botlab_msgs::vision_cone_t v{};
    v.name = kClassNames[c.detection.class_id];
    v.score = c.detection.score;
    v.box[0] = c.detection.box.x;
    v.box[1] = c.detection.box.y;
    v.box[2] = c.detection.box.width;
    v.box[3] = c.detection.box.height;
    const Eigen::Vector3d g = c.range.ground_optical.value_or(Eigen::Vector3d::Constant(std::nan("")));
    for (int i = 0; i < 3; ++i) {
      v.camera_ground[i] = static_cast<float>(g[i]);
      v.camera_box_height[i] = static_cast<float>(c.range.box_height_optical[i]);
    }
    const Eigen::Vector3d b = c.range.ground_base.value_or(Eigen::Vector3d::Constant(std::nan("")));
    v.robot[0] = static_cast<float>(b.x());
    v.robot[1] = static_cast<float>(b.y());
    v.has_map = c.map.has_value();
    v.map[0] = c.map ? static_cast<float>(c.map->x) : 0.0f;
    v.map[1] = c.map ? static_cast<float>(c.map->y) : 0.0f;
    msg.cones.push_back(v);
  }
  msg.num_cones = static_cast<int32_t>(msg.cones.size());
  return msg;
}

}  // namespace botlab::vision
