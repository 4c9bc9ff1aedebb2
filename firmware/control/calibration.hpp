#pragma once
// The motor calibration record, laid out exactly like the real Pico's FRAM record (72 bytes,
// little-endian, no padding):
//   int32 motor_polarity[3], int32 encoder_polarity[3],
//   float slope_pos[3], float itrcpt_pos[3], float slope_neg[3], float itrcpt_neg[3].
// Feed-forward (report eq. 1): duty = slope_pos*v + itrcpt_pos for v >= 0, slope_neg*v + itrcpt_neg
// for v < 0, v the wheel speed in rad/s in the motor frame after polarity correction.
// Validation follows the real firmware's rules; the firmware refuses to drive on a bad record.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "firmware/control/geometry.hpp"

namespace botlab::firmware {

inline constexpr std::size_t kCalibrationRecordBytes = 72;

struct CalibrationRecord {
  std::array<int32_t, 3> motor_polarity{1, 1, 1};
  std::array<int32_t, 3> encoder_polarity{1, 1, 1};
  std::array<float, 3> slope_pos{0.0f, 0.0f, 0.0f};
  std::array<float, 3> itrcpt_pos{0.0f, 0.0f, 0.0f};
  std::array<float, 3> slope_neg{0.0f, 0.0f, 0.0f};
  std::array<float, 3> itrcpt_neg{0.0f, 0.0f, 0.0f};

  bool operator==(const CalibrationRecord&) const = default;

  /// Feed-forward duty for a motor-frame wheel speed (eq. 1); 0 for a speed of exactly 0.
  double feedforward(int motor, double wheel_speed) const;
};

/// The report's Table II means (left = slot 0, right = slot 1; slot 2 unused, filled with valid
/// filler values), all polarities +1. The compiled-in default and the plant's truth.
CalibrationRecord table2_calibration();

/// Packs into the 72-byte FRAM layout.
std::array<uint8_t, kCalibrationRecordBytes> to_bytes(const CalibrationRecord& record);
/// Unpacks; std::nullopt unless exactly 72 bytes.
std::optional<CalibrationRecord> from_bytes(const uint8_t* data, std::size_t size);

/// Checks the real rules on the drive motors (slots 0..num_motors-1): polarities +1 or -1,
/// slopes > 0 and finite, positive intercept >= 0, negative intercept <= 0. Returns an empty
/// string when valid, else a message naming the first bad value, e.g.
/// "slope_neg[1] = -0.02: must be > 0".
/// Heap-free form (what the firmware uses): true when valid; otherwise false and the message in
/// `error` (NUL-terminated, truncated to `capacity`). `error` is set to "" when valid.
bool validate(const CalibrationRecord& record, char* error, std::size_t capacity, int num_motors = kNumDriveMotors);
/// Host convenience: the message as a string ("" when valid).
inline std::string validate(const CalibrationRecord& record, int num_motors = kNumDriveMotors) {
  char buf[160];
  validate(record, buf, sizeof buf, num_motors);
  return std::string(buf);
}

}  // namespace botlab::firmware
