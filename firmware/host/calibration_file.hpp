#pragma once
// Calibration files: the 72-byte binary FRAM image and a readable YAML form of the same record.
//   motor_polarity: [1, 1, 1]
//   encoder_polarity: [1, 1, 1]
//   slope_pos: [0.071, 0.065, 0.068]   # duty per rad/s, v >= 0
//   itrcpt_pos: [...]  slope_neg: [...]  itrcpt_neg: [...]
// Loading checks shape and types (CalibrationFileError naming the file and key); the firmware's
// rules (validate()) are checked separately so a file can be inspected even when invalid.
#include <stdexcept>
#include <string>

#include "firmware/control/calibration.hpp"

namespace botlab::firmware {

class CalibrationFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string calibration_to_yaml(const CalibrationRecord& record);
CalibrationRecord calibration_from_yaml(const std::string& text, const std::string& source = "<yaml>");

void save_calibration_yaml(const std::string& path, const CalibrationRecord& record);
void save_calibration_binary(const std::string& path, const CalibrationRecord& record);
/// By content: exactly 72 bytes that are not YAML text are the binary image, else YAML.
CalibrationRecord load_calibration(const std::string& path);

}  // namespace botlab::firmware
