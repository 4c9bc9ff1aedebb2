#pragma once
// LCM <-> JSON for every mbot_lcm_msgs type, as the MBot Bridge protocol carries them
// (docs/protocol.md): a message is a JSON object with one key per field, nested types are
// objects, arrays are arrays, and int8 arrays (the occupancy grid's cells) are base64 strings.
// Types are found by name ("pose2D_t" or "mbot_lcm_msgs.pose2D_t") or by the fingerprint that
// starts every encoded LCM message. Malformed input gives std::nullopt and an error text, never
// an exception.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace botlab::viewer {

struct LcmTypeInfo {
  std::string name;          // "pose2D_t"
  uint64_t fingerprint = 0;  // the 8 big-endian bytes every encoded message starts with
  /// Encoded LCM bytes -> JSON object; nullopt if the bytes do not decode as this type.
  std::function<std::optional<nlohmann::json>(const uint8_t* data, size_t size)> to_json;
  /// JSON object -> encoded LCM bytes. Missing fields keep their zero value, array counts
  /// (num_ranges, path_length, ...) follow the arrays, and a missing or zero utime is set to
  /// `now_utime`. On a wrong field type, returns nullopt and sets *error naming the field.
  std::function<std::optional<std::vector<uint8_t>>(const nlohmann::json& j, int64_t now_utime, std::string* error)>
      from_json;
};

class LcmTypeRegistry {
 public:
  /// The 26 mbot_lcm_msgs types.
  static const LcmTypeRegistry& mbot();

  /// By name, with or without the "mbot_lcm_msgs." package prefix; nullptr if unknown.
  const LcmTypeInfo* find(std::string_view name) const;
  /// By the fingerprint in the first 8 bytes of an encoded message; nullptr if unknown.
  const LcmTypeInfo* find_by_fingerprint(const uint8_t* data, size_t size) const;
  const std::vector<LcmTypeInfo>& types() const { return types_; }

 private:
  LcmTypeRegistry();
  std::vector<LcmTypeInfo> types_;
};

/// Standard base64 (RFC 4648, with padding).
std::string base64_encode(const uint8_t* data, size_t size);
/// Accepts padded or unpadded input; nullopt on a character outside the alphabet.
std::optional<std::vector<uint8_t>> base64_decode(std::string_view text);

}  // namespace botlab::viewer
