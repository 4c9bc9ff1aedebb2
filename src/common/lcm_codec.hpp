#pragma once
// Safe decoding of LCM messages: a malformed buffer yields std::nullopt, never an exception or a
// crash. lcm-gen's decoders trust variable-array lengths: a negative or huge count makes them
// throw, or overflow an int and read far past the buffer. decode_message() therefore checks each
// variable-length type's count against the bytes actually present before decoding. Their string
// decoders compute length - 1 in int: a length of 0 or INT32_MIN makes them copy gigabytes, so
// every string's length is checked too (at least 1, its terminator, and inside the buffer).
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/mbot_apriltag_array_t.hpp>
#include <mbot_lcm_msgs/mbot_cone_array_t.hpp>
#include <mbot_lcm_msgs/mbot_message_received_t.hpp>
#include <mbot_lcm_msgs/mbot_slam_reset_t.hpp>
#include <mbot_lcm_msgs/slam_status_t.hpp>
#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/particles_t.hpp>
#include <mbot_lcm_msgs/path2D_t.hpp>

#include <cstdint>
#include <exception>
#include <optional>
#include <type_traits>
#include <vector>

namespace botlab {

namespace detail {

// Where the element count sits in the encoding (after the 8-byte fingerprint) and the fewest
// bytes one element takes. Types without variable arrays have no entry.
template <class Msg>
struct ArrayLayout {
  static constexpr bool kHasArray = false;
  static constexpr int64_t kCountOffset = 0;
  static constexpr int64_t kMinElementBytes = 0;
};
#define BOTLAB_ARRAY_LAYOUT(Type, offset, element_bytes)     \
  template <>                                                \
  struct ArrayLayout<mbot_lcm_msgs::Type> {                  \
    static constexpr bool kHasArray = true;                  \
    static constexpr int64_t kCountOffset = offset;          \
    static constexpr int64_t kMinElementBytes = element_bytes; \
  };
// lidar_t: utime; num_ranges; ranges f32, thetas f32, times i64, intensities f32 per ray.
BOTLAB_ARRAY_LAYOUT(lidar_t, 8 + 8, 4 + 4 + 8 + 4)
// occupancy_grid_t: utime; origin_x, origin_y, meters_per_cell; width, height; num_cells; int8 cells.
BOTLAB_ARRAY_LAYOUT(occupancy_grid_t, 8 + 8 + 12 + 8, 1)
// particles_t: utime; num_particles; particle_t = two pose2D_t (20 bytes each) + double.
BOTLAB_ARRAY_LAYOUT(particles_t, 8 + 8, 20 + 20 + 8)
// path2D_t: utime; path_length; pose2D_t.
BOTLAB_ARRAY_LAYOUT(path2D_t, 8 + 8, 20)
// mbot_apriltag_array_t: utime; array_size; tag_id + pose3D_t (48 bytes).
BOTLAB_ARRAY_LAYOUT(mbot_apriltag_array_t, 8 + 8, 4 + 48)
// mbot_cone_array_t: utime; array_size; string (4-byte length + at least the terminator) + pose3D_t.
BOTLAB_ARRAY_LAYOUT(mbot_cone_array_t, 8 + 8, 4 + 1 + 48)
#undef BOTLAB_ARRAY_LAYOUT

inline int64_t read_be_int32(const uint8_t* p) {
  return static_cast<int32_t>((uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]});
}

// A string's 4-byte length at `offset`: at least 1 (the terminator) and inside the buffer.
// Returns the offset after the string, or -1.
inline int64_t skip_string(const uint8_t* bytes, int64_t size, int64_t offset) {
  if (offset < 0 || size - offset < 4) return -1;
  const int64_t len = read_be_int32(bytes + offset);
  if (len < 1 || len > size - offset - 4) return -1;
  return offset + 4 + len;
}

// Types with strings: where they are. Types without strings pass.
template <class Msg>
inline bool strings_ok(const uint8_t*, int64_t) {
  return true;
}
// fingerprint 8; utime 8, creation_time 8; channel.
template <>
inline bool strings_ok<mbot_lcm_msgs::mbot_message_received_t>(const uint8_t* b, int64_t size) {
  return skip_string(b, size, 8 + 8 + 8) >= 0;
}
// fingerprint 8; utime 8, slam_mode 4; map_path.
template <>
inline bool strings_ok<mbot_lcm_msgs::slam_status_t>(const uint8_t* b, int64_t size) {
  return skip_string(b, size, 8 + 8 + 4) >= 0;
}
// fingerprint 8; utime 8, slam_mode 4; slam_map_location; retain_pose.
template <>
inline bool strings_ok<mbot_lcm_msgs::mbot_slam_reset_t>(const uint8_t* b, int64_t size) {
  return skip_string(b, size, 8 + 8 + 4) >= 0;
}
// fingerprint 8; utime 8, array_size 4; per cone: name, pose3D_t (48 bytes).
template <>
inline bool strings_ok<mbot_lcm_msgs::mbot_cone_array_t>(const uint8_t* b, int64_t size) {
  if (size < 8 + 8 + 4) return false;
  const int64_t count = read_be_int32(b + 8 + 8);
  int64_t at = 8 + 8 + 4;
  for (int64_t i = 0; i < count; ++i) {
    at = skip_string(b, size, at);
    if (at < 0 || size - at < 48) return false;
    at += 48;
  }
  return true;
}

}  // namespace detail

template <class Msg>
std::optional<Msg> decode_message(const void* data, int64_t size) {
  if (data == nullptr || size <= 0 || size > INT32_MAX) {
    return std::nullopt;
  }
  using Layout = detail::ArrayLayout<Msg>;
  if constexpr (Layout::kHasArray) {
    const auto* bytes = static_cast<const uint8_t*>(data);
    if (size < Layout::kCountOffset + 4) {
      return std::nullopt;
    }
    const int64_t count = detail::read_be_int32(bytes + Layout::kCountOffset);
    const int64_t remaining = size - Layout::kCountOffset - 4;
    if (count < 0 || count * Layout::kMinElementBytes > remaining) {
      return std::nullopt;
    }
  }
  if (!detail::strings_ok<Msg>(static_cast<const uint8_t*>(data), size)) {
    return std::nullopt;
  }
  Msg msg{};  // value-initialised: GCC cannot see that decode() writes every field
  try {
    if (msg.decode(data, 0, static_cast<int>(size)) < 0) {
      return std::nullopt;
    }
  } catch (const std::exception&) {  // std::length_error / bad_alloc from absurd string lengths
    return std::nullopt;
  }
  return msg;
}

// GCC 12 reports a false -Warray-bounds inside lcm_coretypes.h when it inlines the encoder of a
// message whose variable array it cannot size at compile time; the buffer is exactly
// getEncodedSize() bytes, which is what the encoder writes.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
#endif
template <class Msg>
std::vector<uint8_t> encode_message(const Msg& msg) {
  std::vector<uint8_t> buf(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

}  // namespace botlab
