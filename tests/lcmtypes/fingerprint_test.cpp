// Wire compatibility: every generated mbot_lcm_msgs type has the fingerprint of the real MBot
// stack (docs/protocol.md §1), and survives an encode/decode round trip with every field set.
#include <gtest/gtest.h>

#include <mbot_lcm_msgs/timestamp_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/pose3D_t.hpp>
#include <mbot_lcm_msgs/point3D_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>
#include <mbot_lcm_msgs/twist3D_t.hpp>
#include <mbot_lcm_msgs/mbot_encoders_t.hpp>
#include <mbot_lcm_msgs/mbot_imu_t.hpp>
#include <mbot_lcm_msgs/mbot_motor_vel_t.hpp>
#include <mbot_lcm_msgs/mbot_motor_pwm_t.hpp>
#include <mbot_lcm_msgs/mbot_analog_t.hpp>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/particle_t.hpp>
#include <mbot_lcm_msgs/particles_t.hpp>
#include <mbot_lcm_msgs/path2D_t.hpp>
#include <mbot_lcm_msgs/planner_request_t.hpp>
#include <mbot_lcm_msgs/exploration_status_t.hpp>
#include <mbot_lcm_msgs/slam_status_t.hpp>
#include <mbot_lcm_msgs/mbot_slam_reset_t.hpp>
#include <mbot_lcm_msgs/mbot_message_received_t.hpp>
#include <mbot_lcm_msgs/joy_t.hpp>
#include <mbot_lcm_msgs/mbot_apriltag_t.hpp>
#include <mbot_lcm_msgs/mbot_apriltag_array_t.hpp>
#include <mbot_lcm_msgs/mbot_cone_t.hpp>
#include <mbot_lcm_msgs/mbot_cone_array_t.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace {

struct Fingerprint {
  const char* type;
  uint64_t expected;
  int64_t generated;
};

const std::vector<Fingerprint>& fingerprints() {
  static const std::vector<Fingerprint> table = {
    {"timestamp_t", 0x4d0d41c1f105b12fULL, mbot_lcm_msgs::timestamp_t::getHash()},
    {"pose2D_t", 0x1f317af1246276acULL, mbot_lcm_msgs::pose2D_t::getHash()},
    {"pose3D_t", 0x0732e21117350cf0ULL, mbot_lcm_msgs::pose3D_t::getHash()},
    {"point3D_t", 0x183436663a799608ULL, mbot_lcm_msgs::point3D_t::getHash()},
    {"twist2D_t", 0x85d72aee83523195ULL, mbot_lcm_msgs::twist2D_t::getHash()},
    {"twist3D_t", 0x73dcef9fdef937d7ULL, mbot_lcm_msgs::twist3D_t::getHash()},
    {"mbot_encoders_t", 0xaefa0bcd9e362081ULL, mbot_lcm_msgs::mbot_encoders_t::getHash()},
    {"mbot_imu_t", 0x9ef39a5ffc75e462ULL, mbot_lcm_msgs::mbot_imu_t::getHash()},
    {"mbot_motor_vel_t", 0x8119c7c9136961b1ULL, mbot_lcm_msgs::mbot_motor_vel_t::getHash()},
    {"mbot_motor_pwm_t", 0x76800874d953b1e9ULL, mbot_lcm_msgs::mbot_motor_pwm_t::getHash()},
    {"mbot_analog_t", 0x734fe8798a71f022ULL, mbot_lcm_msgs::mbot_analog_t::getHash()},
    {"lidar_t", 0x89dc5b879a5056cfULL, mbot_lcm_msgs::lidar_t::getHash()},
    {"occupancy_grid_t", 0xd5447e494a66cc92ULL, mbot_lcm_msgs::occupancy_grid_t::getHash()},
    {"particle_t", 0xacc8b8b271c80480ULL, mbot_lcm_msgs::particle_t::getHash()},
    {"particles_t", 0xe2a767ec6d2ab420ULL, mbot_lcm_msgs::particles_t::getHash()},
    {"path2D_t", 0xefadf583af374079ULL, mbot_lcm_msgs::path2D_t::getHash()},
    {"planner_request_t", 0xf0e8bae380b1d5faULL, mbot_lcm_msgs::planner_request_t::getHash()},
    {"exploration_status_t", 0x046ac19319764a5dULL, mbot_lcm_msgs::exploration_status_t::getHash()},
    {"slam_status_t", 0xa45a83d6c1ab3dd6ULL, mbot_lcm_msgs::slam_status_t::getHash()},
    {"mbot_slam_reset_t", 0x41b599f392e6d5c1ULL, mbot_lcm_msgs::mbot_slam_reset_t::getHash()},
    {"mbot_message_received_t", 0x1eae5c6080a6edc7ULL, mbot_lcm_msgs::mbot_message_received_t::getHash()},
    {"joy_t", 0x823ab9f4be9f4706ULL, mbot_lcm_msgs::joy_t::getHash()},
    {"mbot_apriltag_t", 0xb287f45fe95a36c6ULL, mbot_lcm_msgs::mbot_apriltag_t::getHash()},
    {"mbot_apriltag_array_t", 0x815931ba2e0b44c2ULL, mbot_lcm_msgs::mbot_apriltag_array_t::getHash()},
    {"mbot_cone_t", 0x94400f849f3dfca4ULL, mbot_lcm_msgs::mbot_cone_t::getHash()},
    {"mbot_cone_array_t", 0x44c9680399d2d07eULL, mbot_lcm_msgs::mbot_cone_array_t::getHash()}
  };
  return table;
}

TEST(LcmTypes, CoversAll26Types) { EXPECT_EQ(fingerprints().size(), 26u); }

TEST(LcmTypes, FingerprintsMatchTheRealStack) {
  for (const auto& f : fingerprints()) {
    EXPECT_EQ(static_cast<uint64_t>(f.generated), f.expected) << f.type;
  }
}

template <class Msg>
Msg round_trip(const Msg& in) {
  std::vector<uint8_t> buf(static_cast<size_t>(in.getEncodedSize()));
  EXPECT_EQ(in.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  Msg out;
  EXPECT_EQ(out.decode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  // Re-encoding the decoded message gives the same bytes: every field survived.
  std::vector<uint8_t> again(static_cast<size_t>(out.getEncodedSize()));
  out.encode(again.data(), 0, static_cast<int>(again.size()));
  EXPECT_EQ(buf, again) << Msg::getTypeName();
  return out;
}

using namespace mbot_lcm_msgs;

pose2D_t pose(float x) {
  pose2D_t p;
  p.utime = 1700000000000000 + static_cast<int64_t>(x * 1000);
  p.x = x;
  p.y = -x;
  p.theta = 0.5f * x;
  return p;
}

pose3D_t pose3(float x) {
  pose3D_t p;
  p.utime = 42;
  p.x = x, p.y = 2 * x, p.z = 3 * x;
  for (int i = 0; i < 3; ++i) p.angles_rpy[i] = 0.1f * static_cast<float>(i) + x;
  for (int i = 0; i < 4; ++i) p.angles_quat[i] = 0.2f * static_cast<float>(i) - x;
  return p;
}

TEST(LcmTypes, RoundTripScalarsAndFixedArrays) {
  timestamp_t ts;
  ts.utime = 1700000000000000;
  EXPECT_EQ(round_trip(ts).utime, ts.utime);

  EXPECT_FLOAT_EQ(round_trip(pose(1.5f)).theta, 0.75f);
  EXPECT_FLOAT_EQ(round_trip(pose3(2.0f)).angles_quat[3], 0.6f - 2.0f);

  point3D_t pt;
  pt.utime = 7, pt.x = 1, pt.y = 2, pt.z = 3;
  EXPECT_FLOAT_EQ(round_trip(pt).z, 3.0f);

  twist2D_t tw;
  tw.utime = 9, tw.vx = 0.25f, tw.vy = 0.0f, tw.wz = 0.5f;
  EXPECT_FLOAT_EQ(round_trip(tw).wz, 0.5f);

  twist3D_t t3;
  t3.utime = 1, t3.vx = 1, t3.vy = 2, t3.vz = 3, t3.wx = 4, t3.wy = 5, t3.wz = 6;
  EXPECT_FLOAT_EQ(round_trip(t3).wy, 5.0f);

  mbot_encoders_t enc;
  enc.utime = 11;
  for (int i = 0; i < 3; ++i) {
    enc.ticks[i] = (int64_t{1} << 40) + i;
    enc.delta_ticks[i] = -17 * i;
  }
  enc.delta_time = 4545;
  EXPECT_EQ(round_trip(enc).ticks[2], (int64_t{1} << 40) + 2);

  mbot_imu_t imu;
  imu.utime = 12;
  for (int i = 0; i < 3; ++i) imu.gyro[i] = imu.accel[i] = imu.mag[i] = imu.angles_rpy[i] = 0.5f * static_cast<float>(i);
  for (int i = 0; i < 4; ++i) imu.angles_quat[i] = 0.25f * static_cast<float>(i);
  imu.temp = 31.5f;
  EXPECT_FLOAT_EQ(round_trip(imu).temp, 31.5f);

  mbot_motor_vel_t mv;
  mv.utime = 13;
  mv.velocity[0] = 1, mv.velocity[1] = -2, mv.velocity[2] = 0;
  EXPECT_FLOAT_EQ(round_trip(mv).velocity[1], -2.0f);

  mbot_motor_pwm_t pwm;
  pwm.utime = 14;
  pwm.pwm[0] = 0.3f, pwm.pwm[1] = -0.4f, pwm.pwm[2] = 0;
  EXPECT_FLOAT_EQ(round_trip(pwm).pwm[1], -0.4f);

  mbot_analog_t an;
  an.utime = 15;
  for (int i = 0; i < 4; ++i) {
    an.raw[i] = static_cast<int16_t>(-1000 * i);
    an.volts[i] = 3.3f * static_cast<float>(i);
  }
  EXPECT_EQ(round_trip(an).raw[3], -3000);

  planner_request_t req;
  req.utime = 16, req.goal = pose(3.0f), req.require_plan = true;
  EXPECT_TRUE(round_trip(req).require_plan);

  exploration_status_t st;
  st.utime = 17, st.state = exploration_status_t::STATE_RETURNING_HOME, st.status = exploration_status_t::STATUS_COMPLETE;
  EXPECT_EQ(round_trip(st).state, 2);
  EXPECT_EQ(+exploration_status_t::STATE_FAILED_EXPLORATION, 4);  // unary +: the constants have no out-of-line definition
  EXPECT_EQ(+exploration_status_t::STATUS_FAILED, 2);

  joy_t joy;
  joy.timestamp = 18;
  joy.left_analog_X = 0.1f, joy.left_analog_Y = 0.2f, joy.right_analog_X = 0.3f, joy.right_analog_Y = 0.4f;
  joy.right_trigger = 0.5f, joy.left_trigger = 0.6f, joy.dpad_X = -1, joy.dpad_Y = 1;
  joy.button_A = 1, joy.button_B = 0, joy.button_2 = 1, joy.button_X = 0, joy.button_Y = 1, joy.button_5 = 0;
  joy.button_l1 = 1, joy.button_r1 = 0, joy.button_l2 = 1, joy.button_r2 = 0, joy.button_select = 1;
  joy.button_start = 0, joy.button_12 = 1, joy.button_left_analog = 0, joy.button_right_analog = 1, joy.button_15 = 1;
  EXPECT_EQ(round_trip(joy).button_15, 1);
}

TEST(LcmTypes, RoundTripVariableArraysAndStrings) {
  lidar_t scan;
  scan.utime = 20;
  scan.num_ranges = 5;
  for (int i = 0; i < 5; ++i) {
    scan.ranges.push_back(1.0f + static_cast<float>(i));
    scan.thetas.push_back(0.1f * static_cast<float>(i));
    scan.times.push_back(20 + i);
    scan.intensities.push_back(47.0f);
  }
  EXPECT_EQ(round_trip(scan).times[4], 24);

  occupancy_grid_t grid;
  grid.utime = 21, grid.origin_x = -10, grid.origin_y = -10, grid.meters_per_cell = 0.025f;
  grid.width = 3, grid.height = 2, grid.num_cells = 6;
  grid.cells = {-128, -1, 0, 1, 20, 127};
  EXPECT_EQ(round_trip(grid).cells[0], -128);

  particle_t p;
  p.pose = pose(1), p.parent_pose = pose(2), p.weight = 0.125;
  particles_t ps;
  ps.utime = 22, ps.num_particles = 2, ps.particles = {p, p};
  EXPECT_DOUBLE_EQ(round_trip(ps).particles[1].weight, 0.125);

  path2D_t path;
  path.utime = 23, path.path_length = 3, path.path = {pose(0), pose(1), pose(2)};
  EXPECT_FLOAT_EQ(round_trip(path).path[2].x, 2.0f);

  slam_status_t ss;
  ss.utime = 24, ss.slam_mode = 3, ss.map_path = "current.map";
  EXPECT_EQ(round_trip(ss).map_path, "current.map");

  mbot_slam_reset_t reset;
  reset.utime = 25, reset.slam_mode = 2, reset.slam_map_location = "/tmp/x.map", reset.retain_pose = true;
  EXPECT_EQ(round_trip(reset).slam_map_location, "/tmp/x.map");

  mbot_message_received_t ack;
  ack.utime = 26, ack.creation_time = 23, ack.channel = "CONTROLLER_PATH";
  EXPECT_EQ(round_trip(ack).channel, "CONTROLLER_PATH");

  mbot_apriltag_t tag;
  tag.tag_id = 7, tag.pose = pose3(1);
  mbot_apriltag_array_t tags;
  tags.utime = 27, tags.array_size = 1, tags.detections = {tag};
  EXPECT_EQ(round_trip(tags).detections[0].tag_id, 7);

  mbot_cone_t cone;
  cone.name = "red_cone", cone.pose = pose3(2);
  mbot_cone_array_t cones;
  cones.utime = 28, cones.array_size = 2, cones.detections = {cone, cone};
  EXPECT_EQ(round_trip(cones).detections[1].name, "red_cone");
}

TEST(LcmTypes, DecodeRejectsForeignAndTruncatedBuffers) {
  twist2D_t tw;
  tw.utime = 1, tw.vx = 1, tw.vy = 0, tw.wz = 0;
  std::vector<uint8_t> buf(static_cast<size_t>(tw.getEncodedSize()));
  tw.encode(buf.data(), 0, static_cast<int>(buf.size()));
  pose2D_t wrong;  // same size, different fingerprint
  EXPECT_LT(wrong.decode(buf.data(), 0, static_cast<int>(buf.size())), 0);
  twist2D_t shorter;
  EXPECT_LT(shorter.decode(buf.data(), 0, static_cast<int>(buf.size()) - 1), 0);
}

}  // namespace
