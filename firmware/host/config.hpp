#pragma once
// The `firmware` section of config/botlab.yaml: everything the firmware programs read.
//   firmware.control.*      the Pico's control logic (FirmwareParams)
//   firmware.plant.*        the emulated motors/encoders/IMU (plant::PlantParams)
//   firmware.emulator.*     mbot_firmware_emu
//   firmware.bridge.*       mbot_lcm_serial
//   firmware.calibration.*  mbot_calibrate
#include <cstdint>
#include <string>

#include "common/plausibility.hpp"
#include "firmware/control/calibration_routine.hpp"
#include "firmware/control/params.hpp"
#include "firmware/plant/plant.hpp"

namespace botlab::firmware {

struct EmulatorParams {
  double rate_hz = 220.0;
  int64_t seed = 1;
  double garbage_bytes_per_s = 0.0;  // random bytes injected between frames on the Pico -> host line
  template <class V>
  void visit(V& v) {
    v("rate_hz", rate_hz, "control loop rate (Hz)");
    v("seed", seed, "plant random seed");
    v("garbage_bytes_per_s", garbage_bytes_per_s, "random garbage bytes per second injected on the line (tests)");
  }
};

struct BridgeParams {
  double timesync_period_s = 1.0;
  bool publish_timesync = true;
  double reopen_period_s = 1.0;
  PlausibleLimits plausible;  // odometry and velocities from the Pico outside are dropped
  template <class V>
  void visit(V& v) {
    v("timesync_period_s", timesync_period_s, "MBOT_TIMESYNC period (s)");
    v("publish_timesync", publish_timesync, "publish MBOT_TIMESYNC (false: only forward other publishers')");
    v("reopen_period_s", reopen_period_s, "retry period after a device error or unplug (s)");
    v.section("plausible", plausible);
  }
};

struct FirmwareConfig {
  FirmwareParams control;
  plant::PlantParams plant;
  EmulatorParams emulator;
  BridgeParams bridge;
  CalibrationRoutineParams calibration;
  template <class V>
  void visit(V& v) {
    v.section("control", control);
    v.section("plant", plant);
    v.section("emulator", emulator);
    v.section("bridge", bridge);
    v.section("calibration", calibration);
  }
};

}  // namespace botlab::firmware
