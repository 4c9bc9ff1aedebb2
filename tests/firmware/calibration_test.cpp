#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "firmware/control/calibration.hpp"
#include "firmware/control/line_fit.hpp"

using namespace botlab::firmware;

TEST(Calibration, BinaryLayoutIs72BytesLittleEndianInFieldOrder) {
  CalibrationRecord r = table2_calibration();
  r.motor_polarity = {1, -1, 1};
  r.encoder_polarity = {-1, 1, 1};
  const auto bytes = to_bytes(r);
  ASSERT_EQ(bytes.size(), 72u);
  // motor_polarity[1] = -1 at offset 4.
  EXPECT_EQ(bytes[4], 0xff);
  EXPECT_EQ(bytes[7], 0xff);
  // encoder_polarity[0] = -1 at offset 12, encoder_polarity[1] = 1 at 16.
  EXPECT_EQ(bytes[12], 0xff);
  EXPECT_EQ(bytes[16], 0x01);
  EXPECT_EQ(bytes[17], 0x00);
  // slope_pos[0] = 0.071f at offset 24.
  float f;
  const uint8_t raw[4] = {bytes[24], bytes[25], bytes[26], bytes[27]};
  uint32_t u = raw[0] | (raw[1] << 8) | (raw[2] << 16) | (static_cast<uint32_t>(raw[3]) << 24);
  std::memcpy(&f, &u, 4);
  EXPECT_EQ(f, 0.071f);
  // itrcpt_neg[2] is the last float at offset 68.
  const auto back = from_bytes(bytes.data(), bytes.size());
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(*back, r);
  EXPECT_FALSE(from_bytes(bytes.data(), 71).has_value());
  EXPECT_FALSE(from_bytes(nullptr, 72).has_value());
}

TEST(Calibration, Table2IsValidAndFeedForwardFollowsEquation1) {
  const CalibrationRecord r = table2_calibration();
  EXPECT_EQ(validate(r), "");
  EXPECT_NEAR(r.feedforward(kLeft, 5.0), 0.071 * 5.0 + 0.065, 1e-6);
  EXPECT_NEAR(r.feedforward(kRight, -5.0), 0.067 * -5.0 - 0.070, 1e-6);
  EXPECT_EQ(r.feedforward(kLeft, 0.0), 0.0);
}

TEST(Calibration, ValidationNamesTheBadValue) {
  CalibrationRecord r = table2_calibration();
  r.motor_polarity[1] = 0;
  EXPECT_EQ(validate(r), "motor_polarity[1] = 0: must be 1 or -1");
  r = table2_calibration();
  r.encoder_polarity[0] = 2;
  EXPECT_EQ(validate(r), "encoder_polarity[0] = 2: must be 1 or -1");
  r = table2_calibration();
  r.slope_neg[1] = -0.02f;
  EXPECT_EQ(validate(r), "slope_neg[1] = -0.02: must be > 0");
  r = table2_calibration();
  r.itrcpt_pos[0] = -0.01f;
  EXPECT_EQ(validate(r), "itrcpt_pos[0] = -0.01: must be >= 0");
  r = table2_calibration();
  r.itrcpt_neg[1] = 0.05f;
  EXPECT_EQ(validate(r), "itrcpt_neg[1] = 0.05: must be <= 0");
  r = table2_calibration();
  r.slope_pos[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(validate(r).find("slope_pos[0]"), std::string::npos);
  // Slot 2 is unused on the Classic and not checked by default.
  r = table2_calibration();
  r.slope_pos[2] = 0.0f;
  EXPECT_EQ(validate(r), "");
  EXPECT_NE(validate(r, 3), "");
}

TEST(LineFit, RecoversAnExactLineAndRejectsDegenerateInput) {
  double x[5] = {1, 2, 3, 4, 5};
  double y[5];
  for (int i = 0; i < 5; ++i) y[i] = 0.07 * x[i] + 0.065;
  const LineFit f = fit_line(x, y, 5);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.slope, 0.07, 1e-12);
  EXPECT_NEAR(f.intercept, 0.065, 1e-12);
  EXPECT_NEAR(f.rms_residual, 0.0, 1e-12);
  double same[3] = {2, 2, 2};
  EXPECT_FALSE(fit_line(same, y, 3).ok);
  EXPECT_FALSE(fit_line(x, y, 1).ok);
}
