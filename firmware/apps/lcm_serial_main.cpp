// mbot_lcm_serial: the host end of the Pico's serial link, a drop-in for the MBot's own bridge.
// Opens --device (default /dev/mbot_lcm) raw, reopens it every second after an error or unplug,
// publishes MBOT_TIMESYNC every second (and, like every command channel it subscribes to,
// forwards it to the Pico), publishes every Pico topic on its LCM channel, and prints its
// counters (frames in/out, drops by reason) on SIGUSR1 and on exit.
#include <poll.h>
#include <signal.h>

#include <algorithm>

#include <spdlog/spdlog.h>

#include "common/cli.hpp"
#include "common/lcm_bus.hpp"
#include "common/params.hpp"
#include "common/run_main.hpp"
#include "common/time.hpp"
#include "firmware/host/bridge.hpp"
#include "firmware/host/config.hpp"
#include "firmware/host/serial_port.hpp"

namespace {
volatile sig_atomic_t g_stop = 0;
volatile sig_atomic_t g_report = 0;
void on_stop(int) { g_stop = 1; }
void on_usr1(int) { g_report = 1; }
}  // namespace

int main(int argc, char** argv) {
  using namespace botlab;
  using namespace botlab::firmware;
  botlab::cli::App app{"MBot serial <-> LCM bridge"};
  FirmwareConfig cfg;
  params::Binder binder(app);
  binder.bind("firmware", cfg);
  std::string device = "/dev/mbot_lcm";
  std::string lcm_url;
  app.add_option("--device", device, "serial device of the Pico (default /dev/mbot_lcm)");
  add_lcm_url_option(app, lcm_url);
  return run_main(app, argc, argv, "mbot_lcm_serial", [&] {
    const BridgeParams& bp = cfg.bridge;
    auto bus = std::make_unique<LcmBus>(resolve_lcm_url(lcm_url));
    SerialPort port;
    BridgeCore core(*bus, [&](const uint8_t* data, std::size_t n) {
      if (!port.is_open()) {
        ++core.counters().dropped_no_device;
        return false;
      }
      return port.write_all(data, n, 100);
    }, cfg.bridge.plausible);
    core.subscribe_commands();

    struct sigaction sa {};
    sa.sa_handler = on_stop;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    sa.sa_handler = on_usr1;
    sigaction(SIGUSR1, &sa, nullptr);
    signal(SIGPIPE, SIG_IGN);

    const int64_t reopen_us = static_cast<int64_t>(std::max(0.05, bp.reopen_period_s) * 1e6);
    const int64_t timesync_us = static_cast<int64_t>(std::max(0.01, bp.timesync_period_s) * 1e6);
    int64_t next_open = monotonic_us();
    int64_t next_timesync = monotonic_us();
    bool reported_open_failure = false;
    uint8_t rx[4096];
    while (!g_stop) {
      const int64_t now = monotonic_us();
      if (!port.is_open() && now >= next_open) {
        std::string error;
        if (port.open(device, error)) {
          ++core.counters().opens;
          core.on_device_reset();
          spdlog::info("mbot_lcm_serial: opened {}", device);
          reported_open_failure = false;
        } else {
          ++core.counters().open_failures;
          if (!reported_open_failure) spdlog::warn("mbot_lcm_serial: {} (retrying every {:.1f} s)", error, bp.reopen_period_s);
          reported_open_failure = true;
          next_open = now + reopen_us;
        }
      }
      if (bp.publish_timesync && now >= next_timesync) {
        core.publish_timesync(now_utime());
        next_timesync += timesync_us;
        if (next_timesync < now) next_timesync = now + timesync_us;
      }
      pollfd fds[2];
      int nfds = 0;
      fds[nfds++] = pollfd{bus->fileno(), POLLIN, 0};
      const int port_index = port.is_open() ? nfds : -1;
      if (port.is_open()) fds[nfds++] = pollfd{port.fd(), POLLIN, 0};
      int64_t wait_us = 50'000;
      if (bp.publish_timesync) wait_us = std::min(wait_us, std::max<int64_t>(0, next_timesync - now));
      ::poll(fds, static_cast<nfds_t>(nfds), static_cast<int>((wait_us + 999) / 1000));
      if (port_index >= 0 && (fds[port_index].revents & (POLLIN | POLLHUP | POLLERR))) {
        for (;;) {
          const ssize_t r = port.read_some(rx, sizeof rx);
          if (r > 0) {
            core.on_serial_bytes(rx, static_cast<std::size_t>(r));
            continue;
          }
          if (r < 0) {
            ++core.counters().read_errors;
            spdlog::warn("mbot_lcm_serial: {}: read error or unplugged, reopening", device);
            port.close();
            next_open = monotonic_us() + reopen_us;
          }
          break;
        }
      }
      if (fds[0].revents & POLLIN) bus->handle_timeout(0);
      if (g_report) {
        g_report = 0;
        spdlog::info("mbot_lcm_serial counters: {}", core.counters_line());
      }
    }
    spdlog::info("mbot_lcm_serial counters: {}", core.counters_line());
    return 0;
  }, &binder);
}
