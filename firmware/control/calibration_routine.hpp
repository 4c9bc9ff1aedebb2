#pragma once
// The calibration routine, as on the real board but driven from outside (portable, no I/O): it
// finds motor polarity (from the gyro: a positive duty on either motor alone must turn the
// mirror-mounted robot clockwise) and encoder polarity (the counts must follow the motor), then
// steps the duty through `levels` values per direction on both motors at once, measures each
// wheel's steady speed from the encoders and fits duty = m*v + b per wheel and direction by least
// squares (report eq. 1).
//
// Feed it every encoder sample (the firmware's MBOT_ENCODERS, ticks in the board's current
// logical frame) with the latest gyro z rate; send pwm() to the board as MBOT_MOTOR_PWM_CMD after
// each update. Polarities found are relative to the board's current calibration; result()
// composes them with it.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "firmware/control/calibration.hpp"
#include "firmware/control/line_fit.hpp"

namespace botlab::firmware {

struct CalibrationRoutineParams {
  int levels = 20;             // duty levels per direction (>= 2)
  double min_duty = 0.15;
  double max_duty = 0.9;
  double settle_s = 0.25;      // wait after each duty change
  double measure_s = 0.35;     // then average the speed over this long
  double polarity_duty = 0.35;
  double polarity_s = 0.5;
  double pause_s = 0.3;        // motors off between phases
  double min_speed = 0.3;      // rad/s: slower points are below static friction and not fitted
  double ticks_per_rev = 3744.0;
  template <class V>
  void visit(V& v) {
    v("levels", levels, "duty levels per direction");
    v("min_duty", min_duty, "smallest duty level");
    v("max_duty", max_duty, "largest duty level");
    v("settle_s", settle_s, "settling time after each duty change (s)");
    v("measure_s", measure_s, "speed averaging window per level (s)");
    v("polarity_duty", polarity_duty, "duty of the polarity test");
    v("polarity_s", polarity_s, "length of each polarity test (s)");
    v("pause_s", pause_s, "motors off between phases (s)");
    v("min_speed", min_speed, "slowest wheel speed used in the fit (rad/s)");
    v("ticks_per_rev", ticks_per_rev, "encoder counts per wheel revolution");
  }
};

struct CalibrationSample {
  int64_t utime = 0;                 // µs (the encoder message's stamp)
  std::array<int64_t, 2> ticks{};    // left, right
  double gyro_z = 0.0;               // rad/s, latest
};

class CalibrationRoutine {
 public:
  static constexpr int kMaxLevels = 64;
  enum class Phase { kStart, kPolarityLeft, kPause1, kPolarityRight, kPause2, kSteps, kDone, kFailed };

  explicit CalibrationRoutine(const CalibrationRoutineParams& params = {});

  void update(const CalibrationSample& sample);
  /// The duty to command now (slots 0, 1, 2), in the board's current logical frame.
  std::array<float, 3> pwm() const { return pwm_; }
  Phase phase() const { return phase_; }
  bool finished() const { return phase_ == Phase::kDone || phase_ == Phase::kFailed; }
  bool failed() const { return phase_ == Phase::kFailed; }
  const std::string& error() const { return error_; }
  /// 0..1
  double progress() const;

  /// Relative polarities found (valid after the polarity phases).
  std::array<int32_t, 2> motor_polarity() const { return motor_pol_; }
  std::array<int32_t, 2> encoder_polarity() const { return enc_pol_; }
  /// Fits for [wheel][0 = positive, 1 = negative].
  const LineFit& fit(int wheel, int direction) const { return fits_[wheel][direction]; }
  /// The calibration record: polarities composed with `current`, fitted slopes/intercepts;
  /// slot 2 copied from `current`.
  CalibrationRecord result(const CalibrationRecord& current) const;

 private:
  double level_duty(int index) const;  // index over both directions
  void set_both(double duty);
  void finish_polarity(int wheel);
  void fit_all();

  CalibrationRoutineParams params_;
  Phase phase_ = Phase::kStart;
  std::string error_;
  std::array<float, 3> pwm_{};
  int64_t phase_start_ = 0;
  int64_t last_utime_ = 0;
  bool have_last_ = false;
  CalibrationSample last_;
  // polarity phase accumulators
  double gyro_integral_ = 0.0;
  std::array<int64_t, 2> phase_ticks0_{};
  std::array<int32_t, 2> motor_pol_{1, 1};
  std::array<int32_t, 2> enc_pol_{1, 1};
  // steps
  int step_ = 0;
  bool measuring_ = false;
  int64_t measure_start_utime_ = 0;
  std::array<int64_t, 2> measure_ticks0_{};
  int npoints_[2][2] = {{0, 0}, {0, 0}};
  double speed_[2][2][kMaxLevels] = {};
  double duty_[2][2][kMaxLevels] = {};
  LineFit fits_[2][2];
};

}  // namespace botlab::firmware
