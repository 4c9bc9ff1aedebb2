#include "firmware/control/calibration_routine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace botlab::firmware {

namespace {
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
}

CalibrationRoutine::CalibrationRoutine(const CalibrationRoutineParams& params) : params_(params) {
  params_.levels = std::clamp(params_.levels, 2, kMaxLevels);
}

double CalibrationRoutine::level_duty(int index) const {
  const int n = params_.levels;
  const int k = index % n;
  const double d = params_.min_duty + (params_.max_duty - params_.min_duty) * k / (n - 1);
  return index < n ? d : -d;
}

void CalibrationRoutine::set_both(double duty) {
  // Commanded in the corrected frame: undo the relative motor polarity found.
  pwm_ = {static_cast<float>(duty * motor_pol_[0]), static_cast<float>(duty * motor_pol_[1]), 0.0f};
}

double CalibrationRoutine::progress() const {
  switch (phase_) {
    case Phase::kStart: return 0.0;
    case Phase::kPolarityLeft:
    case Phase::kPause1: return 0.02;
    case Phase::kPolarityRight:
    case Phase::kPause2: return 0.05;
    case Phase::kSteps: return 0.05 + 0.95 * step_ / (2.0 * params_.levels);
    default: return 1.0;
  }
}

void CalibrationRoutine::finish_polarity(int wheel) {
  const auto w = static_cast<std::size_t>(wheel);
  const int64_t delta = last_.ticks[w] - phase_ticks0_[w];
  char buf[200];
  if (std::abs(gyro_integral_) < 0.05) {
    std::snprintf(buf, sizeof buf,
                  "%s motor: the robot did not turn (gyro %.3f rad) - is the motor connected and the robot on the floor?",
                  wheel == 0 ? "left" : "right", gyro_integral_);
    error_ = buf;
    phase_ = Phase::kFailed;
    pwm_ = {};
    return;
  }
  if (std::llabs(delta) < 20) {
    std::snprintf(buf, sizeof buf, "%s encoder: only %lld counts while the wheel turned - is it connected?",
                  wheel == 0 ? "left" : "right", static_cast<long long>(delta));
    error_ = buf;
    phase_ = Phase::kFailed;
    pwm_ = {};
    return;
  }
  // Positive duty on either motor alone turns the mirror-mounted robot clockwise (gyro < 0).
  motor_pol_[w] = gyro_integral_ < 0.0 ? 1 : -1;
  // Counts must rise when the motor turns positive (it turned with sign motor_pol_).
  enc_pol_[w] = ((delta > 0) ? 1 : -1) * motor_pol_[w];
}

void CalibrationRoutine::update(const CalibrationSample& s) {
  if (finished()) return;
  const double dt = have_last_ ? static_cast<double>(s.utime - last_utime_) * 1e-6 : 0.0;
  have_last_ = true;
  last_utime_ = s.utime;
  last_ = s;
  const double since = static_cast<double>(s.utime - phase_start_) * 1e-6;
  auto enter = [&](Phase p) {
    phase_ = p;
    phase_start_ = s.utime;
    gyro_integral_ = 0.0;
    phase_ticks0_ = s.ticks;
  };
  switch (phase_) {
    case Phase::kStart:
      enter(Phase::kPolarityLeft);
      pwm_ = {static_cast<float>(params_.polarity_duty), 0.0f, 0.0f};
      break;
    case Phase::kPolarityLeft:
      if (dt > 0.0 && std::isfinite(s.gyro_z)) gyro_integral_ += s.gyro_z * dt;
      if (since >= params_.polarity_s) {
        finish_polarity(0);
        if (failed()) return;
        enter(Phase::kPause1);
        pwm_ = {};
      }
      break;
    case Phase::kPause1:
      if (since >= params_.pause_s) {
        enter(Phase::kPolarityRight);
        pwm_ = {0.0f, static_cast<float>(params_.polarity_duty), 0.0f};
      }
      break;
    case Phase::kPolarityRight:
      if (dt > 0.0 && std::isfinite(s.gyro_z)) gyro_integral_ += s.gyro_z * dt;
      if (since >= params_.polarity_s) {
        finish_polarity(1);
        if (failed()) return;
        enter(Phase::kPause2);
        pwm_ = {};
      }
      break;
    case Phase::kPause2:
      if (since >= params_.pause_s) {
        enter(Phase::kSteps);
        step_ = 0;
        measuring_ = false;
        set_both(level_duty(0));
      }
      break;
    case Phase::kSteps: {
      if (!measuring_ && since >= params_.settle_s) {
        measuring_ = true;
        measure_start_utime_ = s.utime;
        measure_ticks0_ = s.ticks;
      }
      if (measuring_ && since >= params_.settle_s + params_.measure_s) {
        const double window = static_cast<double>(s.utime - measure_start_utime_) * 1e-6;
        const double duty = level_duty(step_);
        const int dir = duty >= 0.0 ? 0 : 1;
        for (std::size_t w = 0; w < 2; ++w) {
          const double turned = static_cast<double>(s.ticks[w] - measure_ticks0_[w]) * enc_pol_[w] * kTwoPi /
                                params_.ticks_per_rev;
          const double speed = window > 0.0 ? turned / window : 0.0;
          if (std::abs(speed) >= params_.min_speed && (speed > 0.0) == (duty > 0.0)) {
            int& n = npoints_[w][dir];
            if (n < kMaxLevels) {
              speed_[w][dir][n] = speed;
              duty_[w][dir][n] = duty;
              ++n;
            }
          }
        }
        ++step_;
        if (step_ >= 2 * params_.levels) {
          pwm_ = {};
          fit_all();
          return;
        }
        phase_start_ = s.utime;
        measuring_ = false;
        set_both(level_duty(step_));
      }
      break;
    }
    default: break;
  }
}

void CalibrationRoutine::fit_all() {
  for (int w = 0; w < 2; ++w)
    for (int d = 0; d < 2; ++d) {
      fits_[w][d] = fit_line(speed_[w][d], duty_[w][d], static_cast<std::size_t>(npoints_[w][d]));
      if (!fits_[w][d].ok || npoints_[w][d] < 3) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s wheel, %s direction: only %d usable duty levels, cannot fit",
                      w == 0 ? "left" : "right", d == 0 ? "positive" : "negative", npoints_[w][d]);
        error_ = buf;
        phase_ = Phase::kFailed;
        return;
      }
    }
  phase_ = Phase::kDone;
}

CalibrationRecord CalibrationRoutine::result(const CalibrationRecord& current) const {
  CalibrationRecord r = current;
  for (std::size_t w = 0; w < 2; ++w) {
    r.motor_polarity[w] = current.motor_polarity[w] * motor_pol_[w];
    r.encoder_polarity[w] = current.encoder_polarity[w] * enc_pol_[w];
    r.slope_pos[w] = static_cast<float>(fits_[w][0].slope);
    r.itrcpt_pos[w] = static_cast<float>(fits_[w][0].intercept);
    r.slope_neg[w] = static_cast<float>(fits_[w][1].slope);
    r.itrcpt_neg[w] = static_cast<float>(fits_[w][1].intercept);
  }
  return r;
}

}  // namespace botlab::firmware
