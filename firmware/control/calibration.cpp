#include "firmware/control/calibration.hpp"

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace botlab::firmware {

double CalibrationRecord::feedforward(int motor, double wheel_speed) const {
  if (motor < 0 || motor >= kNumMotorSlots || wheel_speed == 0.0 || !std::isfinite(wheel_speed)) return 0.0;
  const auto m = static_cast<std::size_t>(motor);
  if (wheel_speed > 0.0) return slope_pos[m] * wheel_speed + itrcpt_pos[m];
  return slope_neg[m] * wheel_speed + itrcpt_neg[m];
}

CalibrationRecord table2_calibration() {
  CalibrationRecord r;
  r.slope_pos = {0.071f, 0.065f, 0.068f};
  r.itrcpt_pos = {0.065f, 0.071f, 0.068f};
  r.slope_neg = {0.066f, 0.067f, 0.068f};
  r.itrcpt_neg = {-0.070f, -0.070f, -0.070f};
  return r;
}

namespace {
void put_u32(uint8_t* out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<uint8_t>(v >> (8 * i));
}
uint32_t get_u32(const uint8_t* in) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(in[i]) << (8 * i);
  return v;
}
}  // namespace

std::array<uint8_t, kCalibrationRecordBytes> to_bytes(const CalibrationRecord& r) {
  std::array<uint8_t, kCalibrationRecordBytes> out{};
  uint8_t* p = out.data();
  for (int32_t v : r.motor_polarity) put_u32(p, static_cast<uint32_t>(v)), p += 4;
  for (int32_t v : r.encoder_polarity) put_u32(p, static_cast<uint32_t>(v)), p += 4;
  for (const auto* arr : {&r.slope_pos, &r.itrcpt_pos, &r.slope_neg, &r.itrcpt_neg})
    for (float v : *arr) put_u32(p, std::bit_cast<uint32_t>(v)), p += 4;
  return out;
}

std::optional<CalibrationRecord> from_bytes(const uint8_t* data, std::size_t size) {
  if (data == nullptr || size != kCalibrationRecordBytes) return std::nullopt;
  CalibrationRecord r;
  const uint8_t* p = data;
  for (auto& v : r.motor_polarity) v = static_cast<int32_t>(get_u32(p)), p += 4;
  for (auto& v : r.encoder_polarity) v = static_cast<int32_t>(get_u32(p)), p += 4;
  for (auto* arr : {&r.slope_pos, &r.itrcpt_pos, &r.slope_neg, &r.itrcpt_neg})
    for (float& v : *arr) v = std::bit_cast<float>(get_u32(p)), p += 4;
  return r;
}

bool validate(const CalibrationRecord& r, char* error, std::size_t capacity, int num_motors) {
  char scratch[1];
  if (error == nullptr || capacity == 0) {
    error = scratch;
    capacity = sizeof scratch;
  }
  error[0] = '\0';
  auto bad_float = [&](const char* name, int i, float v, const char* rule) {
    std::snprintf(error, capacity, "%s[%d] = %g: must be %s", name, i, static_cast<double>(v), rule);
    return false;
  };
  if (num_motors < 0 || num_motors > kNumMotorSlots) num_motors = kNumMotorSlots;
  for (int i = 0; i < num_motors; ++i) {
    const auto m = static_cast<std::size_t>(i);
    if (r.motor_polarity[m] != 1 && r.motor_polarity[m] != -1) {
      std::snprintf(error, capacity, "motor_polarity[%d] = %d: must be 1 or -1", i, static_cast<int>(r.motor_polarity[m]));
      return false;
    }
    if (r.encoder_polarity[m] != 1 && r.encoder_polarity[m] != -1) {
      std::snprintf(error, capacity, "encoder_polarity[%d] = %d: must be 1 or -1", i,
                    static_cast<int>(r.encoder_polarity[m]));
      return false;
    }
    if (!std::isfinite(r.slope_pos[m]) || !(r.slope_pos[m] > 0.0f)) return bad_float("slope_pos", i, r.slope_pos[m], "> 0");
    if (!std::isfinite(r.itrcpt_pos[m]) || !(r.itrcpt_pos[m] >= 0.0f))
      return bad_float("itrcpt_pos", i, r.itrcpt_pos[m], ">= 0");
    if (!std::isfinite(r.slope_neg[m]) || !(r.slope_neg[m] > 0.0f)) return bad_float("slope_neg", i, r.slope_neg[m], "> 0");
    if (!std::isfinite(r.itrcpt_neg[m]) || !(r.itrcpt_neg[m] <= 0.0f))
      return bad_float("itrcpt_neg", i, r.itrcpt_neg[m], "<= 0");
  }
  return true;
}

}  // namespace botlab::firmware
