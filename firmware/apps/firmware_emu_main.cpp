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
#include "firmware/emu/pico_stream.hpp"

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
    if (!fw.status().calibration_ok)
      spdlog::warn("mbot_firmware_emu: calibration invalid, refusing to drive: {}", fw.status().calibration_error);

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
    PicoStream stream(pico, cfg.emulator.garbage_bytes_per_s, static_cast<uint64_t>(cfg.emulator.seed) ^ 0x5eedULL);
    const int fd = pty.master_fd();
    const PicoStream::Read read = [fd](uint8_t* data, std::size_t n) { return static_cast<long>(::read(fd, data, n)); };
    const PicoStream::Write write = [fd](const uint8_t* data, std::size_t n) {
      const ssize_t w = ::write(fd, data, n);
      if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return 0L;
      return static_cast<long>(w);
    };
    PeriodicTimer timer(1.0 / rate);
    const auto report = [&] { spdlog::info("mbot_firmware_emu counters: {}", stream.counters_line(timer.overruns())); };
    const int64_t start_us = monotonic_us();
    int64_t last_us = start_us;
    while (!g_stop) {
      const int64_t now_us = monotonic_us();
      stream.period(static_cast<double>(now_us - last_us) * 1e-6, read, write);
      last_us = now_us;
      if (g_report) {
        g_report = 0;
        report();
      }
      if (duration_s > 0.0 && static_cast<double>(now_us - start_us) * 1e-6 >= duration_s) break;
      timer.wait();
    }
    report();
    if (!symlink_path.empty()) {
      std::error_code ec;
      std::filesystem::remove(symlink_path, ec);
    }
    return 0;
  }, &binder);
}
