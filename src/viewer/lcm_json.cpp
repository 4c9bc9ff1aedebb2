#include "viewer/lcm_json.hpp"

#include <mbot_lcm_msgs/exploration_status_t.hpp>
#include <mbot_lcm_msgs/joy_t.hpp>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/mbot_analog_t.hpp>
#include <mbot_lcm_msgs/mbot_apriltag_array_t.hpp>
#include <mbot_lcm_msgs/mbot_apriltag_t.hpp>
#include <mbot_lcm_msgs/mbot_cone_array_t.hpp>
#include <mbot_lcm_msgs/mbot_cone_t.hpp>
#include <mbot_lcm_msgs/mbot_encoders_t.hpp>
#include <mbot_lcm_msgs/mbot_imu_t.hpp>
#include <mbot_lcm_msgs/mbot_message_received_t.hpp>
#include <mbot_lcm_msgs/mbot_motor_pwm_t.hpp>
#include <mbot_lcm_msgs/mbot_motor_vel_t.hpp>
#include <mbot_lcm_msgs/mbot_slam_reset_t.hpp>
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/particle_t.hpp>
#include <mbot_lcm_msgs/particles_t.hpp>
#include <mbot_lcm_msgs/path2D_t.hpp>
#include <mbot_lcm_msgs/planner_request_t.hpp>
#include <mbot_lcm_msgs/point3D_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/pose3D_t.hpp>
#include <mbot_lcm_msgs/slam_status_t.hpp>
#include <mbot_lcm_msgs/timestamp_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>
#include <mbot_lcm_msgs/twist3D_t.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "common/lcm_codec.hpp"

namespace botlab::viewer {

using nlohmann::json;

// ---- field lists: one visit_fields() per type, naming every field in declaration order ----------
namespace fields {
using namespace mbot_lcm_msgs;
#define BOTLAB_VISIT(Type)                                                 \
  template <class M, class F>                                              \
    requires std::is_same_v<std::remove_const_t<M>, mbot_lcm_msgs::Type> \
  void visit_fields(M& m, F&& f)
// clang-format off
BOTLAB_VISIT(exploration_status_t) { f("utime", m.utime); f("state", m.state); f("status", m.status); }
BOTLAB_VISIT(joy_t) { f("timestamp", m.timestamp); f("left_analog_X", m.left_analog_X); f("left_analog_Y", m.left_analog_Y); f("right_analog_X", m.right_analog_X); f("right_analog_Y", m.right_analog_Y); f("right_trigger", m.right_trigger); f("left_trigger", m.left_trigger); f("dpad_X", m.dpad_X); f("dpad_Y", m.dpad_Y); f("button_A", m.button_A); f("button_B", m.button_B); f("button_2", m.button_2); f("button_X", m.button_X); f("button_Y", m.button_Y); f("button_5", m.button_5); f("button_l1", m.button_l1); f("button_r1", m.button_r1); f("button_l2", m.button_l2); f("button_r2", m.button_r2); f("button_select", m.button_select); f("button_start", m.button_start); f("button_12", m.button_12); f("button_left_analog", m.button_left_analog); f("button_right_analog", m.button_right_analog); f("button_15", m.button_15); }
BOTLAB_VISIT(lidar_t) { f("utime", m.utime); f("num_ranges", m.num_ranges); f("ranges", m.ranges); f("thetas", m.thetas); f("times", m.times); f("intensities", m.intensities); }
BOTLAB_VISIT(mbot_analog_t) { f("utime", m.utime); f("raw", m.raw); f("volts", m.volts); }
BOTLAB_VISIT(pose3D_t) { f("utime", m.utime); f("x", m.x); f("y", m.y); f("z", m.z); f("angles_rpy", m.angles_rpy); f("angles_quat", m.angles_quat); }
BOTLAB_VISIT(mbot_apriltag_t) { f("tag_id", m.tag_id); f("pose", m.pose); }
BOTLAB_VISIT(mbot_apriltag_array_t) { f("utime", m.utime); f("array_size", m.array_size); f("detections", m.detections); }
BOTLAB_VISIT(mbot_cone_t) { f("name", m.name); f("pose", m.pose); }
BOTLAB_VISIT(mbot_cone_array_t) { f("utime", m.utime); f("array_size", m.array_size); f("detections", m.detections); }
BOTLAB_VISIT(mbot_encoders_t) { f("utime", m.utime); f("ticks", m.ticks); f("delta_ticks", m.delta_ticks); f("delta_time", m.delta_time); }
BOTLAB_VISIT(mbot_imu_t) { f("utime", m.utime); f("gyro", m.gyro); f("accel", m.accel); f("mag", m.mag); f("angles_rpy", m.angles_rpy); f("angles_quat", m.angles_quat); f("temp", m.temp); }
BOTLAB_VISIT(mbot_message_received_t) { f("utime", m.utime); f("creation_time", m.creation_time); f("channel", m.channel); }
BOTLAB_VISIT(mbot_motor_pwm_t) { f("utime", m.utime); f("pwm", m.pwm); }
BOTLAB_VISIT(mbot_motor_vel_t) { f("utime", m.utime); f("velocity", m.velocity); }
BOTLAB_VISIT(mbot_slam_reset_t) { f("utime", m.utime); f("slam_mode", m.slam_mode); f("slam_map_location", m.slam_map_location); f("retain_pose", m.retain_pose); }
BOTLAB_VISIT(occupancy_grid_t) { f("utime", m.utime); f("origin_x", m.origin_x); f("origin_y", m.origin_y); f("meters_per_cell", m.meters_per_cell); f("width", m.width); f("height", m.height); f("num_cells", m.num_cells); f("cells", m.cells); }
BOTLAB_VISIT(pose2D_t) { f("utime", m.utime); f("x", m.x); f("y", m.y); f("theta", m.theta); }
BOTLAB_VISIT(particle_t) { f("pose", m.pose); f("parent_pose", m.parent_pose); f("weight", m.weight); }
BOTLAB_VISIT(particles_t) { f("utime", m.utime); f("num_particles", m.num_particles); f("particles", m.particles); }
BOTLAB_VISIT(path2D_t) { f("utime", m.utime); f("path_length", m.path_length); f("path", m.path); }
BOTLAB_VISIT(planner_request_t) { f("utime", m.utime); f("goal", m.goal); f("require_plan", m.require_plan); }
BOTLAB_VISIT(point3D_t) { f("utime", m.utime); f("x", m.x); f("y", m.y); f("z", m.z); }
BOTLAB_VISIT(slam_status_t) { f("utime", m.utime); f("slam_mode", m.slam_mode); f("map_path", m.map_path); }
BOTLAB_VISIT(timestamp_t) { f("utime", m.utime); }
BOTLAB_VISIT(twist2D_t) { f("utime", m.utime); f("vx", m.vx); f("vy", m.vy); f("wz", m.wz); }
BOTLAB_VISIT(twist3D_t) { f("utime", m.utime); f("vx", m.vx); f("vy", m.vy); f("vz", m.vz); f("wx", m.wx); f("wy", m.wy); f("wz", m.wz); }
// clang-format on
#undef BOTLAB_VISIT
}  // namespace fields

namespace {

template <class T>
concept Struct = requires(T& t) { fields::visit_fields(t, [](const char*, auto&) {}); };

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};

class FieldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ---- to JSON ------------------------------------------------------------------------------------
template <class T>
json value_to_json(const T& v) {
  if constexpr (std::is_same_v<T, std::vector<int8_t>>) {
    return base64_encode(reinterpret_cast<const uint8_t*>(v.data()), v.size());
  } else if constexpr (std::is_floating_point_v<T>) {
    // JSON has no NaN/inf: they become null (a lidar may report NaN ranges).
    return std::isfinite(v) ? json(v) : json(nullptr);
  } else if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
    return json(v);
  } else if constexpr (IsVector<T>::value || std::is_array_v<T>) {
    json arr = json::array();
    for (const auto& e : v) arr.push_back(value_to_json(e));
    return arr;
  } else {
    static_assert(Struct<T>, "unhandled LCM field type");
    json obj = json::object();
    fields::visit_fields(v, [&](const char* name, const auto& field) { obj[name] = value_to_json(field); });
    return obj;
  }
}

// ---- from JSON ----------------------------------------------------------------------------------
template <class T>
void value_from_json(const json& j, T& v, const std::string& path) {
  if constexpr (std::is_same_v<T, std::vector<int8_t>>) {
    if (j.is_string()) {
      const auto bytes = base64_decode(j.get<std::string>());
      if (!bytes) throw FieldError(path + ": not valid base64");
      v.assign(bytes->begin(), bytes->end());
      return;
    }
    if (!j.is_array()) throw FieldError(path + ": expected an array or a base64 string");
    v.resize(j.size());
    for (size_t i = 0; i < j.size(); ++i) value_from_json(j[i], v[i], path + "[" + std::to_string(i) + "]");
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!j.is_string()) throw FieldError(path + ": expected a string");
    v = j.get<std::string>();
  } else if constexpr (std::is_floating_point_v<T>) {
    if (j.is_null()) {
      v = std::numeric_limits<T>::quiet_NaN();
    } else if (j.is_number() || j.is_boolean()) {
      v = j.get<T>();
    } else {
      throw FieldError(path + ": expected a number");
    }
  } else if constexpr (std::is_arithmetic_v<T>) {
    if (j.is_boolean()) {
      v = j.get<bool>() ? 1 : 0;
    } else if (j.is_number_integer()) {
      const auto x = j.get<int64_t>();
      if (x < static_cast<int64_t>(std::numeric_limits<T>::min()) || x > static_cast<int64_t>(std::numeric_limits<T>::max())) {
        throw FieldError(path + ": " + std::to_string(x) + " out of range");
      }
      v = static_cast<T>(x);
    } else if (j.is_number_float()) {
      const double x = j.get<double>();
      if (!(x == std::floor(x)) || x < static_cast<double>(std::numeric_limits<T>::min()) ||
          x > static_cast<double>(std::numeric_limits<T>::max())) {
        throw FieldError(path + ": expected an integer");
      }
      v = static_cast<T>(x);
    } else {
      throw FieldError(path + ": expected an integer");
    }
  } else if constexpr (IsVector<T>::value) {
    if (!j.is_array()) throw FieldError(path + ": expected an array");
    v.resize(j.size());
    for (size_t i = 0; i < j.size(); ++i) value_from_json(j[i], v[i], path + "[" + std::to_string(i) + "]");
  } else if constexpr (std::is_array_v<T>) {
    constexpr size_t n = std::extent_v<T>;
    if (!j.is_array() || j.size() != n) throw FieldError(path + ": expected an array of " + std::to_string(n));
    for (size_t i = 0; i < n; ++i) value_from_json(j[i], v[i], path + "[" + std::to_string(i) + "]");
  } else {
    static_assert(Struct<T>, "unhandled LCM field type");
    if (!j.is_object()) throw FieldError(path + ": expected an object");
    fields::visit_fields(v, [&](const char* name, auto& field) {
      const auto it = j.find(name);
      if (it != j.end()) value_from_json(*it, field, path.empty() ? std::string(name) : path + "." + name);
    });
  }
}

// Array counts follow the arrays; parallel arrays must agree (or be absent: zero-filled).
template <class M>
void fix_counts(M&) {}
template <>
void fix_counts(mbot_lcm_msgs::lidar_t& m) {
  const size_t n = m.ranges.size();
  auto fit = [&](auto& vec, const char* name) {
    if (vec.empty()) vec.resize(n);
    if (vec.size() != n) throw FieldError(std::string(name) + ": length differs from ranges");
  };
  fit(m.thetas, "thetas");
  fit(m.times, "times");
  fit(m.intensities, "intensities");
  m.num_ranges = static_cast<int32_t>(n);
}
template <>
void fix_counts(mbot_lcm_msgs::occupancy_grid_t& m) {
  m.num_cells = static_cast<int32_t>(m.cells.size());
}
template <>
void fix_counts(mbot_lcm_msgs::particles_t& m) {
  m.num_particles = static_cast<int32_t>(m.particles.size());
}
template <>
void fix_counts(mbot_lcm_msgs::path2D_t& m) {
  m.path_length = static_cast<int32_t>(m.path.size());
}
template <>
void fix_counts(mbot_lcm_msgs::mbot_apriltag_array_t& m) {
  m.array_size = static_cast<int32_t>(m.detections.size());
}
template <>
void fix_counts(mbot_lcm_msgs::mbot_cone_array_t& m) {
  m.array_size = static_cast<int32_t>(m.detections.size());
}

template <class M>
LcmTypeInfo make_info(const char* name) {
  LcmTypeInfo info;
  info.name = name;
  info.fingerprint = static_cast<uint64_t>(M::getHash());
  info.to_json = [](const uint8_t* data, size_t size) -> std::optional<json> {
    const auto msg = decode_message<M>(data, static_cast<int64_t>(size));
    if (!msg) return std::nullopt;
    return value_to_json(*msg);
  };
  info.from_json = [](const json& j, int64_t now_utime, std::string* error) -> std::optional<std::vector<uint8_t>> {
    M msg{};
    try {
      if (!j.is_object()) throw FieldError("data: expected an object");
      value_from_json(j, msg, "");
      fix_counts(msg);
    } catch (const std::exception& e) {  // FieldError, or nlohmann's own on odd numbers
      if (error) *error = e.what();
      return std::nullopt;
    }
    if constexpr (requires { msg.utime; }) {
      if (msg.utime == 0) msg.utime = now_utime;
    }
    return encode_message(msg);
  };
  return info;
}

}  // namespace

LcmTypeRegistry::LcmTypeRegistry() {
  using namespace mbot_lcm_msgs;
#define BOTLAB_TYPE(T) types_.push_back(make_info<T>(#T))
  BOTLAB_TYPE(timestamp_t);
  BOTLAB_TYPE(pose2D_t);
  BOTLAB_TYPE(pose3D_t);
  BOTLAB_TYPE(point3D_t);
  BOTLAB_TYPE(twist2D_t);
  BOTLAB_TYPE(twist3D_t);
  BOTLAB_TYPE(mbot_encoders_t);
  BOTLAB_TYPE(mbot_imu_t);
  BOTLAB_TYPE(mbot_motor_vel_t);
  BOTLAB_TYPE(mbot_motor_pwm_t);
  BOTLAB_TYPE(mbot_analog_t);
  BOTLAB_TYPE(lidar_t);
  BOTLAB_TYPE(occupancy_grid_t);
  BOTLAB_TYPE(particle_t);
  BOTLAB_TYPE(particles_t);
  BOTLAB_TYPE(path2D_t);
  BOTLAB_TYPE(planner_request_t);
  BOTLAB_TYPE(exploration_status_t);
  BOTLAB_TYPE(slam_status_t);
  BOTLAB_TYPE(mbot_slam_reset_t);
  BOTLAB_TYPE(mbot_message_received_t);
  BOTLAB_TYPE(joy_t);
  BOTLAB_TYPE(mbot_apriltag_t);
  BOTLAB_TYPE(mbot_apriltag_array_t);
  BOTLAB_TYPE(mbot_cone_t);
  BOTLAB_TYPE(mbot_cone_array_t);
#undef BOTLAB_TYPE
}

const LcmTypeRegistry& LcmTypeRegistry::mbot() {
  static const LcmTypeRegistry registry;
  return registry;
}

const LcmTypeInfo* LcmTypeRegistry::find(std::string_view name) const {
  constexpr std::string_view kPackage = "mbot_lcm_msgs.";
  if (name.substr(0, kPackage.size()) == kPackage) name.remove_prefix(kPackage.size());
  for (const auto& t : types_) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

const LcmTypeInfo* LcmTypeRegistry::find_by_fingerprint(const uint8_t* data, size_t size) const {
  if (data == nullptr || size < 8) return nullptr;
  uint64_t fp = 0;
  for (int i = 0; i < 8; ++i) fp = (fp << 8) | data[i];
  for (const auto& t : types_) {
    if (t.fingerprint == fp) return &t;
  }
  return nullptr;
}

namespace {
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
}

std::string base64_encode(const uint8_t* data, size_t size) {
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const uint32_t v = (uint32_t{data[i]} << 16) | (uint32_t{data[i + 1]} << 8) | data[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == size) {
    const uint32_t v = uint32_t{data[i]} << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == size) {
    const uint32_t v = (uint32_t{data[i]} << 16) | (uint32_t{data[i + 1]} << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::optional<std::vector<uint8_t>> base64_decode(std::string_view text) {
  while (!text.empty() && text.back() == '=') text.remove_suffix(1);
  std::vector<uint8_t> out;
  out.reserve(text.size() * 3 / 4);
  uint32_t acc = 0;
  int bits = 0;
  for (const char c : text) {
    int v = -1;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    else if (c >= '0' && c <= '9') v = c - '0' + 52;
    else if (c == '+') v = 62;
    else if (c == '/') v = 63;
    if (v < 0) return std::nullopt;
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<uint8_t>((acc >> bits) & 0xFF));
    }
  }
  if (bits >= 6) return std::nullopt;  // a lone trailing character cannot carry a byte
  return out;
}

}  // namespace botlab::viewer
