#pragma once
// VisionResult -> LCM: MBOT_CONE_ARRAY in upstream's convention (name = class, pose.x lateral,
// pose.z forward, millimetres, camera frame), MBOT_APRILTAG_ARRAY (x, y, z in mm, rpy, quaternion)
// and botlab's VISION_CONES (robot and map frames, metres).
#include <cstdint>

#include <botlab_msgs/vision_cone_array_t.hpp>
#include <mbot_lcm_msgs/mbot_apriltag_array_t.hpp>
#include <mbot_lcm_msgs/mbot_cone_array_t.hpp>

#include "vision/vision_pipeline.hpp"

namespace botlab::vision {

mbot_lcm_msgs::mbot_cone_array_t to_cone_array(const VisionResult& result, int64_t utime);
mbot_lcm_msgs::mbot_apriltag_array_t to_apriltag_array(const VisionResult& result, int64_t utime);
botlab_msgs::vision_cone_array_t to_vision_cones(const VisionResult& result, int64_t utime);

}  // namespace botlab::vision
