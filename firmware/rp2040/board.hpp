#pragma once
// The RP2040's hardware behind one interface, so the portable firmware (firmware/control,
// firmware/protocol) runs on the Pico unchanged. A pico-sdk port implements Board with:
//   time_us()          timer_hw (time_us_64)
//   read_encoders()    the PIO quadrature-encoder program, one state machine per motor
//   read_imu()         the BHI160B over I2C (i2c0), latest sample and its sequence number
//   battery_volts()    ADC channel 3 through the board's divider
//   set_duty()         hardware_pwm slices driving the H-bridges (sign = direction pin)
//   usb_read/write()   TinyUSB CDC interface 2 (the data link, /dev/mbot_lcm on the host);
//                      interface 0 is the debug console (/dev/mbot_tty)
//   load_calibration() the 72-byte calibration record from the FRAM (I2C)
// ControlLoop is the main loop's body: one tick() per control period (nominally 220 Hz).
// No heap, no exceptions, no RTTI (scripts/rp2040_build.sh checks the linked image).
// Nothing here implements Board for real hardware yet: the pico-sdk is not packaged for Debian 12.
#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/control/firmware.hpp"
#include "firmware/protocol/firmware_link.hpp"

namespace botlab::firmware::rp2040 {

class Board {
 public:
  virtual uint64_t time_us() = 0;
  virtual void read_encoders(std::array<int64_t, kNumMotorSlots>& counts) = 0;
  /// Fills `imu` with the latest sample; false while the IMU has none.
  virtual bool read_imu(ImuReading& imu) = 0;
  virtual float battery_volts() = 0;
  virtual void set_duty(const std::array<float, kNumMotorSlots>& duty) = 0;
  /// Non-blocking: bytes the host sent (0 if none) / bytes accepted (the rest is dropped).
  virtual std::size_t usb_read(uint8_t* out, std::size_t capacity) = 0;
  virtual std::size_t usb_write(const uint8_t* data, std::size_t n) = 0;
  /// false: no valid record stored (the firmware then refuses to drive).
  virtual bool load_calibration(CalibrationRecord& record) = 0;

 protected:
  // Not virtual and not public: boards are static objects, never deleted through a Board*, so no
  // deleting destructor (and no reference to operator delete) ends up in the image.
  ~Board() = default;
};

struct LoopStats {
  uint64_t ticks = 0;
  uint64_t usb_bytes_in = 0;
  uint64_t usb_bytes_out = 0;
  uint64_t usb_bytes_dropped = 0;  // the host was not reading
};

class ControlLoop {
 public:
  ControlLoop(Board& board, Firmware& firmware, protocol::FirmwareLink& link)
      : board_(board), firmware_(firmware), link_(link) {}
  /// One control tick: host bytes in, sensors, Firmware::step, duties out, telemetry out.
  void tick(double dt);
  const LoopStats& stats() const { return stats_; }

 private:
  Board& board_;
  Firmware& firmware_;
  protocol::FirmwareLink& link_;
  HardwareInputs inputs_{};
  uint8_t rx_[256] = {};
  uint8_t tx_[protocol::FirmwareLink::kMaxTelemetryBytes] = {};
  LoopStats stats_;
};

}  // namespace botlab::firmware::rp2040
