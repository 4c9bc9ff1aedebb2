#include "firmware/rp2040/board.hpp"

namespace botlab::firmware::rp2040 {

void ControlLoop::tick(double dt) {
  for (std::size_t n; (n = board_.usb_read(rx_, sizeof rx_)) > 0;) {
    stats_.usb_bytes_in += n;
    link_.receive(rx_, n);
  }
  board_.read_encoders(inputs_.encoder_counts);
  inputs_.imu.valid = board_.read_imu(inputs_.imu);
  inputs_.battery_volts = board_.battery_volts();
  board_.set_duty(firmware_.step(inputs_, dt).duty);
  const std::size_t n = link_.encode_telemetry(tx_, sizeof tx_);
  if (n > 0) {
    const std::size_t sent = board_.usb_write(tx_, n);
    stats_.usb_bytes_out += sent;
    stats_.usb_bytes_dropped += n - sent;
  }
  ++stats_.ticks;
}

}  // namespace botlab::firmware::rp2040
