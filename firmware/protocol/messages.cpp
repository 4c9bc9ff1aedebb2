#include "firmware/protocol/messages.hpp"

#include <bit>

namespace botlab::protocol {

namespace {
class Writer {
 public:
  explicit Writer(uint8_t* out) : p_(out) {}
  void u(uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) *p_++ = static_cast<uint8_t>(v >> (8 * i));
  }
  void i64(int64_t v) { u(static_cast<uint64_t>(v), 8); }
  void i32(int32_t v) { u(static_cast<uint32_t>(v), 4); }
  void i16(int16_t v) { u(static_cast<uint16_t>(v), 2); }
  void f32(float v) { u(std::bit_cast<uint32_t>(v), 4); }
  template <std::size_t N>
  void f32s(const float (&a)[N]) {
    for (float v : a) f32(v);
  }

 private:
  uint8_t* p_;
};

class Reader {
 public:
  explicit Reader(const uint8_t* in) : p_(in) {}
  uint64_t u(int bytes) {
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(*p_++) << (8 * i);
    return v;
  }
  int64_t i64() { return static_cast<int64_t>(u(8)); }
  int32_t i32() { return static_cast<int32_t>(static_cast<uint32_t>(u(4))); }
  int16_t i16() { return static_cast<int16_t>(static_cast<uint16_t>(u(2))); }
  float f32() { return std::bit_cast<float>(static_cast<uint32_t>(u(4))); }
  template <std::size_t N>
  void f32s(float (&a)[N]) {
    for (float& v : a) v = f32();
  }

 private:
  const uint8_t* p_;
};
}  // namespace

void pack(const mbot_lcm_msgs::timestamp_t& m, uint8_t* out) { Writer(out).i64(m.utime); }
void pack(const mbot_lcm_msgs::pose2D_t& m, uint8_t* out) {
  Writer w(out);
  w.i64(m.utime), w.f32(m.x), w.f32(m.y), w.f32(m.theta);
}
void pack(const mbot_lcm_msgs::twist2D_t& m, uint8_t* out) {
  Writer w(out);
  w.i64(m.utime), w.f32(m.vx), w.f32(m.vy), w.f32(m.wz);
}
void pack(const mbot_lcm_msgs::mbot_imu_t& m, uint8_t* out) {
  Writer w(out);
  w.i64(m.utime);
  w.f32s(m.gyro), w.f32s(m.accel), w.f32s(m.mag), w.f32s(m.angles_rpy), w.f32s(m.angles_quat);
  w.f32(m.temp);
}
void pack(const mbot_lcm_msgs::mbot_encoders_t& m, uint8_t* out) {
  Writer w(out);
  w.i64(m.utime);
  for (int64_t t : m.ticks) w.i64(t);
  for (int32_t d : m.delta_ticks) w.i32(d);
  w.i32(m.delta_time);
}
void pack(const mbot_lcm_msgs::mbot_analog_t& m, uint8_t* out) {
  Writer w(out);
  w.i64(m.utime);
  for (int16_t r : m.raw) w.i16(r);
  w.f32s(m.volts);
}
void pack(const mbot_lcm_msgs::mbot_motor_pwm_t& m, uint8_t* out) {
  Writer w(out);
  w.i64(m.utime), w.f32s(m.pwm);
}
void pack(const mbot_lcm_msgs::mbot_motor_vel_t& m, uint8_t* out) {
  Writer w(out);
  w.i64(m.utime), w.f32s(m.velocity);
}

#define BOTLAB_CHECK_SIZE(Type)                                              \
  if (in == nullptr || size != kPayloadSize<mbot_lcm_msgs::Type>) return false; \
  Reader r(in)

bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::timestamp_t& m) {
  BOTLAB_CHECK_SIZE(timestamp_t);
  m.utime = r.i64();
  return true;
}
bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::pose2D_t& m) {
  BOTLAB_CHECK_SIZE(pose2D_t);
  m.utime = r.i64(), m.x = r.f32(), m.y = r.f32(), m.theta = r.f32();
  return true;
}
bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::twist2D_t& m) {
  BOTLAB_CHECK_SIZE(twist2D_t);
  m.utime = r.i64(), m.vx = r.f32(), m.vy = r.f32(), m.wz = r.f32();
  return true;
}
bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::mbot_imu_t& m) {
  BOTLAB_CHECK_SIZE(mbot_imu_t);
  m.utime = r.i64();
  r.f32s(m.gyro), r.f32s(m.accel), r.f32s(m.mag), r.f32s(m.angles_rpy), r.f32s(m.angles_quat);
  m.temp = r.f32();
  return true;
}
bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::mbot_encoders_t& m) {
  BOTLAB_CHECK_SIZE(mbot_encoders_t);
  m.utime = r.i64();
  for (int64_t& t : m.ticks) t = r.i64();
  for (int32_t& d : m.delta_ticks) d = r.i32();
  m.delta_time = r.i32();
  return true;
}
bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::mbot_analog_t& m) {
  BOTLAB_CHECK_SIZE(mbot_analog_t);
  m.utime = r.i64();
  for (int16_t& v : m.raw) v = r.i16();
  r.f32s(m.volts);
  return true;
}
bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::mbot_motor_pwm_t& m) {
  BOTLAB_CHECK_SIZE(mbot_motor_pwm_t);
  m.utime = r.i64(), r.f32s(m.pwm);
  return true;
}
bool unpack(const uint8_t* in, std::size_t size, mbot_lcm_msgs::mbot_motor_vel_t& m) {
  BOTLAB_CHECK_SIZE(mbot_motor_vel_t);
  m.utime = r.i64(), r.f32s(m.velocity);
  return true;
}

}  // namespace botlab::protocol
