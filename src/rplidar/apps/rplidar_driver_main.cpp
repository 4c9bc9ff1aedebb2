// rplidar_driver: the SLAMTEC RPLidar A1 on a serial port (115200 8N1, default /dev/rplidar) to
// LIDAR (lidar_t, one message per revolution; conventions in rplidar/assembler.hpp and
// docs/protocol.md). Start-up: STOP, GET_HEALTH (an error status is reported, the lidar RESET
// and asked again), GET_INFO (logged), motor on (DTR cleared), SCAN. A read error or hang-up
// (unplugged) is reported and the device reopened every reconnect_interval_s; a scan that goes
// quiet for no_data_timeout_s is restarted. On exit: STOP, motor off (DTR set), counters.
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>

#include <csignal>
#include <spdlog/spdlog.h>
#include <string>

#include "common/channels.hpp"
#include "common/cli.hpp"
#include "common/lcm_bus.hpp"
#include "common/params.hpp"
#include "common/time.hpp"
#include "firmware/host/serial_port.hpp"
#include "rplidar/assembler.hpp"
#include "rplidar/decoder.hpp"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

using namespace botlab;
using namespace botlab::rplidar;

struct Listener : ResponseListener {
  LcmBus* bus = nullptr;
  RevolutionAssembler* assembler = nullptr;
  int64_t now = 0;  // host time of the bytes being decoded
  int64_t last_node_mono = 0;
  bool have_info = false, have_health = false, scan_started = false;
  DeviceInfo info;
  Health health;
  uint64_t published = 0;
  void on_node(const RawNode& node) override {
    last_node_mono = monotonic_us();
    if (auto scan = assembler->add(node, now)) {
      bus->publish(channels::kLidar, *scan);
      ++published;
    }
  }
  void on_info(const DeviceInfo& i) override {
    info = i;
    have_info = true;
  }
  void on_health(const Health& h) override {
    health = h;
    have_health = true;
  }
  void on_scan_started() override { scan_started = true; }
};

/// Motor through DTR, as the A1's USB adapter wires it: DTR clear = spin, DTR set = stop.
/// A pseudo-terminal (the simulator) has no modem lines; that is not an error.
void set_motor(int fd, bool on, bool enabled) {
  if (!enabled || fd < 0) return;
  int bits = TIOCM_DTR;
  if (ioctl(fd, on ? TIOCMBIC : TIOCMBIS, &bits) != 0) {
    static bool warned = false;
    if (!warned) spdlog::info("rplidar_driver: no DTR on this device (a pseudo-terminal?): motor not controlled");
    warned = true;
  }
}

void sleep_s(double s) {
  const int64_t until = monotonic_us() + static_cast<int64_t>(s * 1e6);
  while (!g_stop && monotonic_us() < until) poll(nullptr, 0, 20);
}

}  // namespace

int main(int argc, char** argv) {
  botlab::cli::App app{"rplidar_driver: SLAMTEC RPLidar A1 (serial) -> LIDAR"};
  std::string device = "/dev/rplidar", url;
  double duration_s = 0.0;
  RplidarParams params;
  app.add_option("--device", device, "serial device of the lidar (default /dev/rplidar)");
  app.add_option("--duration", duration_s, "stop after this many seconds (0 = until SIGINT/SIGTERM)");
  add_lcm_url_option(app, url);
  params::Binder binder(app);
  binder.bind("rplidar", params, "rplidar.");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  try {
    if (!binder.apply()) return 0;
    validate(params);
  } catch (const std::exception& e) {
    spdlog::error("rplidar_driver: {}", e.what());
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  std::unique_ptr<LcmBus> bus;
  try {
    bus = std::make_unique<LcmBus>(resolve_lcm_url(url));
  } catch (const std::exception& e) {
    spdlog::error("rplidar_driver: {}", e.what());
    return 1;
  }
  firmware::SerialPort port;
  ResponseDecoder decoder;
  RevolutionAssembler assembler(params);
  Listener listener;
  listener.bus = bus.get();
  listener.assembler = &assembler;
  const int64_t mono_start = monotonic_us();
  uint64_t reconnects = 0, health_errors = 0, restarts = 0;
  std::string last_open_error;

  const auto expired = [&] { return duration_s > 0.0 && monotonic_us() - mono_start >= static_cast<int64_t>(duration_s * 1e6); };
  // Reads and decodes for up to timeout_s or until done(); false when the device was lost.
  const auto pump = [&](double timeout_s, const auto& done) {
    const int64_t until = monotonic_us() + static_cast<int64_t>(timeout_s * 1e6);
    uint8_t buf[4096];
    while (!g_stop && !expired() && !done() && monotonic_us() < until) {
      pollfd p{port.fd(), POLLIN, 0};
      const int r = poll(&p, 1, 50);
      if (r < 0) continue;
      if (r == 0) continue;
      for (;;) {
        const ssize_t got = port.read_some(buf, sizeof buf);
        if (got < 0) {
          spdlog::warn("rplidar_driver: {}: device lost (unplugged?); reconnecting", device);
          port.close();
          return false;
        }
        if (got == 0) break;
        listener.now = now_utime();
        decoder.feed(buf, static_cast<std::size_t>(got), listener);
      }
    }
    return true;
  };
  const auto send = [&](Command c) {
    const auto bytes = encode_request(c);
    return port.write_all(bytes.data(), bytes.size());
  };

  while (!g_stop && !expired()) {
    if (!port.is_open()) {
      std::string error;
      if (!port.open(device, error)) {
        if (error != last_open_error) spdlog::warn("rplidar_driver: cannot open {}; retrying every {} s", error, params.reconnect_interval_s);
        last_open_error = error;
        sleep_s(params.reconnect_interval_s);
        continue;
      }
      last_open_error.clear();
      ++reconnects;
      spdlog::info("rplidar_driver: opened {}", device);
    }
    // Stop whatever it was doing, drop what it already sent, ask for its health.
    send(Command::kStop);
    sleep_s(0.01);
    tcflush(port.fd(), TCIFLUSH);
    decoder.reset();
    assembler.reset();
    listener.have_health = listener.have_info = listener.scan_started = false;
    if (!send(Command::kGetHealth) || !pump(params.response_timeout_s, [&] { return listener.have_health; })) continue;
    if (!listener.have_health) {
      if (!g_stop && !expired()) spdlog::warn("rplidar_driver: {}: no answer to GET_HEALTH; retrying", device);
      sleep_s(params.reconnect_interval_s);
      continue;
    }
    if (listener.health.status == HealthStatus::kError) {
      ++health_errors;
      spdlog::error("rplidar_driver: lidar health: error (code 0x{:04x}); resetting it", listener.health.error_code);
      send(Command::kReset);
      sleep_s(params.reset_wait_s);
      continue;
    }
    if (listener.health.status == HealthStatus::kWarning) {
      spdlog::warn("rplidar_driver: lidar health: warning (code 0x{:04x})", listener.health.error_code);
    }
    if (!send(Command::kGetInfo) || !pump(params.response_timeout_s, [&] { return listener.have_info; })) continue;
    if (listener.have_info) {
      spdlog::info("rplidar_driver: model {}, firmware {}.{:02d}, hardware {}, serial {}", listener.info.model,
                   listener.info.firmware_major, listener.info.firmware_minor, listener.info.hardware,
                   serial_hex(listener.info));
    }
    set_motor(port.fd(), true, params.motor_control);
    if (!send(Command::kScan) || !pump(params.response_timeout_s, [&] { return listener.scan_started; })) continue;
    if (!listener.scan_started) {
      if (!g_stop && !expired()) spdlog::warn("rplidar_driver: {}: no answer to SCAN; restarting", device);
      continue;
    }
    spdlog::info("rplidar_driver: scanning");
    listener.last_node_mono = monotonic_us();
    bool lost = false;
    while (!g_stop && !expired()) {
      if (!pump(0.2, [] { return false; })) {
        lost = true;
        break;
      }
      if (monotonic_us() - listener.last_node_mono > static_cast<int64_t>(params.no_data_timeout_s * 1e6)) {
        spdlog::warn("rplidar_driver: no scan data for {} s; restarting the lidar", params.no_data_timeout_s);
        ++restarts;
        break;
      }
    }
    if (lost) sleep_s(params.reconnect_interval_s);
  }
  if (port.is_open()) {
    send(Command::kStop);
    set_motor(port.fd(), false, params.motor_control);
  }
  const ResponseStats& d = decoder.stats();
  const AssemblerStats& a = assembler.stats();
  spdlog::info("rplidar_driver: {} scans published; nodes {} ok, {} bytes resynced, {} bytes outside responses, "
               "{} unknown descriptors; revolutions dropped: {} partial, {} short, {} long; {} opens, {} health errors, "
               "{} restarts",
               listener.published, d.nodes, d.resync_bytes, d.bytes_discarded, d.unknown_descriptors, a.dropped_partial,
               a.dropped_short, a.dropped_long, reconnects, health_errors, restarts);
  return 0;
}
