// mbot_calibrate: runs the motor calibration routine on a board (real or emulated) through the
// serial bridge: raw duty on MBOT_MOTOR_PWM_CMD, speeds from MBOT_ENCODERS, turn direction from
// MBOT_IMU. Writes the result as YAML and as the 72-byte FRAM image, and says whether the firmware
// would accept it. mbot_lcm_serial must be running (it provides the timesync).
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>

#include "common/channels.hpp"
#include "common/cli.hpp"
#include "common/lcm_bus.hpp"
#include "common/params.hpp"
#include "common/run_main.hpp"
#include "common/time.hpp"
#include "firmware/control/calibration_routine.hpp"
#include "firmware/host/calibration_file.hpp"
#include "firmware/host/config.hpp"

int main(int argc, char** argv) {
  using namespace botlab;
  using namespace botlab::firmware;
  botlab::cli::App app{"MBot Classic motor calibration over the serial bridge"};
  FirmwareConfig cfg;
  params::Binder binder(app);
  binder.bind("firmware", cfg);
  std::string lcm_url, current_path;
  std::string yaml_path = "mbot_calibration.yaml";
  std::string bin_path = "mbot_calibration.bin";
  double timeout_s = 120.0;
  add_lcm_url_option(app, lcm_url);
  app.add_option("--output-yaml", yaml_path, "readable calibration file to write");
  app.add_option("--output-bin", bin_path, "72-byte FRAM image to write");
  app.add_option("--current", current_path,
                 "the board's current calibration (polarities are found relative to it; default: all +1)");
  app.add_option("--timeout", timeout_s, "give up after this many seconds");
  return run_main(app, argc, argv, "mbot_calibrate", [&] {
    CalibrationRecord current = table2_calibration();
    std::unique_ptr<LcmBus> bus;
    try {
      if (!current_path.empty()) current = load_calibration(current_path);
      bus = std::make_unique<LcmBus>(resolve_lcm_url(lcm_url));
    } catch (const std::exception& e) {
      spdlog::error("mbot_calibrate: {}", e.what());
      return 2;
    }

    CalibrationRoutine routine(cfg.calibration);
    double gyro_z = 0.0;
    int64_t encoder_msgs = 0;
    std::array<float, 3> last_sent{};
    int64_t last_sent_us = 0;
    auto send = [&](const std::array<float, 3>& pwm) {
      mbot_lcm_msgs::mbot_motor_pwm_t cmd{};
      cmd.utime = now_utime();
      for (int i = 0; i < 3; ++i) cmd.pwm[i] = pwm[static_cast<std::size_t>(i)];
      bus->publish(channels::kMotorPwmCmd, cmd);
      last_sent = pwm;
      last_sent_us = monotonic_us();
    };
    bus->subscribe<mbot_lcm_msgs::mbot_imu_t>(channels::kImu, [&](const mbot_lcm_msgs::mbot_imu_t& m) { gyro_z = m.gyro[2]; });
    int last_percent = -1;
    bus->subscribe<mbot_lcm_msgs::mbot_encoders_t>(channels::kEncoders, [&](const mbot_lcm_msgs::mbot_encoders_t& m) {
      ++encoder_msgs;
      CalibrationSample s;
      s.utime = m.utime;
      s.ticks = {m.ticks[0], m.ticks[1]};
      s.gyro_z = gyro_z;
      routine.update(s);
      if (routine.pwm() != last_sent || monotonic_us() - last_sent_us > 50'000) send(routine.pwm());
      const int percent = static_cast<int>(100.0 * routine.progress());
      if (percent / 10 != last_percent / 10) spdlog::info("mbot_calibrate: {}%", percent);
      last_percent = percent;
    });

    const Stopwatch clock;
    while (!routine.finished()) {
      bus->handle_timeout(50);
      if (encoder_msgs == 0 && clock.elapsed_seconds() > 3.0) {
        spdlog::error("mbot_calibrate: no MBOT_ENCODERS messages: is mbot_lcm_serial running?");
        return 1;
      }
      if (clock.elapsed_seconds() > timeout_s) {
        send({0.0f, 0.0f, 0.0f});
        spdlog::error("mbot_calibrate: timed out after {:.0f} s", timeout_s);
        return 1;
      }
    }
    for (int i = 0; i < 3; ++i) send({0.0f, 0.0f, 0.0f});
    if (routine.failed()) {
      spdlog::error("mbot_calibrate: failed: {}", routine.error());
      return 1;
    }
    const CalibrationRecord result = routine.result(current);
    for (int w = 0; w < 2; ++w)
      for (int d = 0; d < 2; ++d) {
        const LineFit& f = routine.fit(w, d);
        std::printf("mbot_calibrate: %s %s: slope %.5f intercept %.5f (%zu points, rms %.5f)\n", w == 0 ? "left" : "right",
                    d == 0 ? "pos" : "neg", f.slope, f.intercept, f.points, f.rms_residual);
      }
    std::printf("mbot_calibrate: motor_polarity %d %d encoder_polarity %d %d\n", result.motor_polarity[0],
                result.motor_polarity[1], result.encoder_polarity[0], result.encoder_polarity[1]);
    try {
      save_calibration_yaml(yaml_path, result);
      save_calibration_binary(bin_path, result);
    } catch (const std::exception& e) {
      spdlog::error("mbot_calibrate: {}", e.what());
      return 1;
    }
    const std::string problem = validate(result);
    if (!problem.empty()) {
      spdlog::error("mbot_calibrate: the firmware would refuse this calibration: {}", problem);
      return 1;
    }
    std::printf("mbot_calibrate: wrote %s and %s\n", yaml_path.c_str(), bin_path.c_str());
    return 0;
  }, &binder);
}
