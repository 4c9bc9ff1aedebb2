// mbot_firmware_emu: the MBot Classic's Pico, emulated. Runs the firmware library at 220 Hz in
// real time against the motor/encoder/IMU plant and speaks the serial protocol on a
// pseudo-terminal, exactly as the board does on /dev/mbot_lcm. Prints "mbot_firmware_emu: pty
// PATH" on stdout once the line is up; counters on SIGUSR1 and on exit (stderr).
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "common/cli.hpp"
#include "common/params.hpp"
#include "common/robot_model.hpp"
#include "common/run_main.hpp"
#include "common/time.hpp"
#include "firmware/host/calibration_file.hpp"
#include "firmware/host/config.hpp"
#include "firmware/host/robot_geometry.hpp"
#include "firmware/host/serial_port.hpp"
#include "firmware/emu/emulated_pico.hpp"

namespace {
volatile sig_atomic_t g_stop = 0;
volatile sig_atomic_t g_report = 0;
void on_stop(int) { g_stop = 1; }
void on_usr1(int) { g_report = 1; }
}  // namespace

int main(int argc, char** argv) {
  using namespace botlab;
  using namespace botlab::firmware;
  botlab::cli::App app{"Emulated MBot Classic motor board (Pico) on a pseudo-terminal"};
  FirmwareConfig cfg;
  params::Binder binder(app);
  binder.bind("firmware", cfg);
  std::string calibration_path, symlink_path, urdf_path;
  double duration_s = 0.0;
  app.add_option("--calibration", calibration_path, "calibration file (72-byte binary or YAML; default: Table II)");
  app.add_option("--symlink", symlink_path, "also make PATH a symlink to the pty (e.g. /tmp/mbot_lcm)");
  app.add_option("--urdf", urdf_path, "robot description (default: the shipped URDF)");
  app.add_option("--duration", duration_s, "exit after this many seconds (0: run until SIGINT/SIGTERM)");
  return run_main(app, argc, argv, "mbot_firmware_emu", [&] {
    RobotModel model;
    CalibrationRecord calibration = table2_calibration();
    try {
      model = urdf_path.empty() ? default_robot_model() : load_robot_model(urdf_path);
      if (!calibration_path.empty()) calibration = load_calibration(calibration_path);
    } catch (const std::exception& e) {
      spdlog::error("mbot_firmware_emu: {}", e.what());
      return 2;
    }
    apply_geometry(model, cfg.plant);
    Geometry geometry = geometry_from(model);
    geometry.encoder_ticks_per_rev = cfg.plant.ticks_per_rev;

    EmulatedPico pico(cfg.control, geometry, calibration, cfg.plant, static_cast<uint64_t>(cfg.emulator.seed));
    const Firmware& fw = pico.firmware();
    const protocol::FirmwareLink& link = pico.link();
    const plant::Plant& plant = pico.plant();
    if (!fw.status().calibration_ok)
      spdlog::warn("mbot_firmware_emu: calibration invalid, refusing to drive: {}", fw.status().calibration_error);
    plant::Rng garbage_rng(static_cast<uint64_t>(cfg.emulator.seed) ^ 0x5eedULL);

    PseudoTerminal pty;
    std::string error;
    if (!pty.open(error)) {
      spdlog::error("mbot_firmware_emu: {}", error);
      return 1;
    }
    if (!symlink_path.empty()) {
      std::error_code ec;
      std::filesystem::remove(symlink_path, ec);
      std::filesystem::create_symlink(pty.slave_path(), symlink_path, ec);
      if (ec) spdlog::warn("mbot_firmware_emu: cannot link {}: {}", symlink_path, ec.message());
    }
    std::printf("mbot_firmware_emu: pty %s\n", pty.slave_path().c_str());
    std::fflush(stdout);

    struct sigaction sa {};
    sa.sa_handler = on_stop;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    sa.sa_handler = on_usr1;
    sigaction(SIGUSR1, &sa, nullptr);
    signal(SIGPIPE, SIG_IGN);

    const double rate = cfg.emulator.rate_hz > 0.0 ? cfg.emulator.rate_hz : 220.0;
    const int64_t period_ns = static_cast<int64_t>(1e9 / rate);
    std::vector<uint8_t> pending;
    pending.reserve(1 << 16);
    constexpr std::size_t kMaxPending = 1 << 16;
    uint64_t bytes_out = 0, bursts_dropped = 0, overruns = 0, garbage_injected = 0, write_errors = 0;
    double garbage_credit = 0.0;
    uint8_t rx[4096];
    uint8_t tx[protocol::FirmwareLink::kMaxTelemetryBytes];

    auto report = [&] {
      const auto& d = link.decoder_stats();
      const auto& s = fw.status();
      spdlog::info(
          "mbot_firmware_emu counters: ticks={} overruns={} bytes_out={} bursts_dropped={} garbage_injected={} "
          "write_errors={} bytes_in={} frames_in={} bytes_discarded={} bad_header_checksum={} bad_payload_checksum={} "
          "unknown_topic={} bad_length={} wrong_direction={} timesyncs={} commands={} commands_ignored={} "
          "timesync_losses={} command_timeouts={} mode={} true_x={:.4f} true_y={:.4f} true_theta={:.4f}",
          s.ticks, overruns, bytes_out, bursts_dropped, garbage_injected, write_errors, d.bytes_in, d.frames_ok,
          d.bytes_discarded, d.bad_header_checksum, d.bad_payload_checksum, d.unknown_topic, d.bad_length,
          link.stats().wrong_direction, s.timesyncs, s.commands_accepted, s.commands_ignored, s.timesync_losses,
          s.command_timeouts, to_string(s.mode), plant.state().pose.x, plant.state().pose.y, plant.state().pose.theta);
    };

    timespec next{};
    clock_gettime(CLOCK_MONOTONIC, &next);
    int64_t last_us = monotonic_us();
    const int64_t start_us = last_us;
    while (!g_stop) {
      // One control tick with the measured interval.
      const int64_t now_us = monotonic_us();
      const double dt = static_cast<double>(now_us - last_us) * 1e-6;
      last_us = now_us;
      const std::size_t n = pico.tick(dt, tx, sizeof tx);
      // Host -> Pico bytes, after the tick: the firmware's clock is now the time they are read at,
      // as the Pico's free-running clock would be (a timesync read against the previous tick's
      // clock would make every telemetry stamp late by the time since that tick).
      for (;;) {
        const ssize_t r = ::read(pty.master_fd(), rx, sizeof rx);
        if (r <= 0) break;
        pico.receive(rx, static_cast<std::size_t>(r));
      }
      // Pico -> host bytes: this tick's telemetry, then any injected garbage.
      if (n > 0) {
        if (pending.size() + n + 256 > kMaxPending) {
          ++bursts_dropped;
        } else {
          pending.insert(pending.end(), tx, tx + n);
          garbage_credit += cfg.emulator.garbage_bytes_per_s * dt;
          while (garbage_credit >= 1.0) {
            pending.push_back(static_cast<uint8_t>(garbage_rng.next_u64() & 0xFF));
            ++garbage_injected;
            garbage_credit -= 1.0;
          }
        }
      }
      while (!pending.empty()) {
        const ssize_t w = ::write(pty.master_fd(), pending.data(), pending.size());
        if (w <= 0) {
          if (w < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) ++write_errors;
          break;
        }
        bytes_out += static_cast<uint64_t>(w);
        pending.erase(pending.begin(), pending.begin() + w);
      }
      if (g_report) {
        g_report = 0;
        report();
      }
      if (duration_s > 0.0 && static_cast<double>(now_us - start_us) * 1e-6 >= duration_s) break;
      // Sleep to the next deadline; if we fell behind by more than a period, start afresh.
      next.tv_nsec += period_ns;
      while (next.tv_nsec >= 1'000'000'000) next.tv_nsec -= 1'000'000'000, ++next.tv_sec;
      timespec now{};
      clock_gettime(CLOCK_MONOTONIC, &now);
      const int64_t late_ns = (now.tv_sec - next.tv_sec) * 1'000'000'000LL + (now.tv_nsec - next.tv_nsec);
      if (late_ns > period_ns) {
        ++overruns;
        next = now;
      }
      while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr) == EINTR && !g_stop) {
      }
    }
    report();
    if (!symlink_path.empty()) {
      std::error_code ec;
      std::filesystem::remove(symlink_path, ec);
    }
    return 0;
  }, &binder);
}
