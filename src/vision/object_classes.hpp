#pragma once
// The objects the camera looks for: the five toy-cone colours and the AprilTag blocks, in the
// class order the detector, the datasets (classes.txt) and the messages use, with their sizes.
#include <array>
#include <optional>
#include <string>

namespace botlab::vision {

inline constexpr int kNumClasses = 6;
inline constexpr std::array<const char*, kNumClasses> kClassNames = {
    "blue_cone", "green_cone", "pink_cone", "red_cone", "yellow_cone", "block"};
inline constexpr int kBlockClass = 5;

inline constexpr double kConeHeight = 0.080;      // m
inline constexpr double kConeBaseRadius = 0.040;  // m
inline constexpr double kBlockSize = 0.054;       // m, the cube's edge = the tag's full width
/// tagCustom48h12 is 10 cells wide with its black border 6 cells wide; AprilTag poses take the
/// border's edge: 54 mm x 6 / 10.
inline constexpr double kTagBorderSize = kBlockSize * 6.0 / 10.0;

inline bool is_cone(int class_id) { return class_id >= 0 && class_id < kBlockClass; }

/// The class id of a name ("red_cone" or just "red"), if it is one.
inline std::optional<int> class_from_name(const std::string& name) {
  for (int i = 0; i < kNumClasses; ++i) {
    const std::string n = kClassNames[i];
    if (name == n || (is_cone(i) && name + "_cone" == n)) return i;
  }
  return std::nullopt;
}

}  // namespace botlab::vision
