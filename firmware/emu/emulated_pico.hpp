#pragma once
// The whole emulated motor board in one object: firmware + plant + serial link. This is what
// mbot_firmware_emu runs behind its pseudo-terminal, and what a simulator embeds to run offline
// (deterministic for a seed, as fast as it likes):
//
//   EmulatedPico pico(params, geometry, calibration, plant_params, seed);
//   pico.receive(bytes, n);                 // frames from the host (or pico.firmware().on_*())
//   std::size_t n = pico.tick(dt, out, cap); // plant advances dt with the held duty, firmware
//                                            // steps, out gets this tick's telemetry frames
//   pico.firmware().telemetry();            // the same tick as messages
//   pico.plant().state().pose;              // ground truth
#include <cstddef>
#include <cstdint>

#include "firmware/control/firmware.hpp"
#include "firmware/plant/plant.hpp"
#include "firmware/protocol/firmware_link.hpp"

namespace botlab::firmware {

class EmulatedPico {
 public:
  EmulatedPico(const FirmwareParams& params, const Geometry& geometry, const CalibrationRecord& calibration,
               const plant::PlantParams& plant_params, uint64_t seed)
      : firmware_(params, geometry, calibration), link_(firmware_), plant_(plant_params, seed) {}
  EmulatedPico(const EmulatedPico&) = delete;
  EmulatedPico& operator=(const EmulatedPico&) = delete;

  /// Bytes from the host.
  void receive(const uint8_t* data, std::size_t n) { link_.receive(data, n); }

  /// One control tick of dt seconds. Writes the tick's telemetry frames into out (nothing before
  /// the first timesync, or if capacity < protocol::FirmwareLink::kMaxTelemetryBytes) and
  /// returns their size.
  std::size_t tick(double dt, uint8_t* out = nullptr, std::size_t capacity = 0) {
    plant_.advance(dt);
    plant_.set_duty(firmware_.step(plant_.hardware_inputs(), dt).duty);
    return out != nullptr ? link_.encode_telemetry(out, capacity) : 0;
  }

  Firmware& firmware() { return firmware_; }
  const Firmware& firmware() const { return firmware_; }
  protocol::FirmwareLink& link() { return link_; }
  plant::Plant& plant() { return plant_; }
  const plant::Plant& plant() const { return plant_; }

 private:
  Firmware firmware_;
  protocol::FirmwareLink link_;
  plant::Plant plant_;
};

}  // namespace botlab::firmware
