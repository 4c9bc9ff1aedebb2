// A small RP2040 test image: the portable firmware behind rp2040::ControlLoop on a simulated board
// (encoders follow the duty, a still IMU, the host's timesync and a velocity command waiting on
// USB). It links the whole control path the Pico runs, so its size is the firmware's size, and
// under qemu-arm's instruction trace (scripts/rp2040_build.sh, firmware/rp2040/qemu_start.cpp) the code
// between the two botlab_mark() calls is exactly kMeasuredTicks control ticks.
// Checks (exit code 0 = all good): calibration accepted, body-velocity mode, telemetry sent, the
// robot moved forward. That nothing allocates is checked on the linked image's symbol table.
#include <cstddef>
#include <cstdint>

#include "firmware/control/calibration.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/topics.hpp"
#include "firmware/rp2040/board.hpp"

#ifdef BOTLAB_QEMU_USER
#include <cstdio>
extern "C" void botlab_write(const char* s, std::size_t n);
#endif

// No replacement operator new here: the image must not reference any allocation function at all
// (scripts/rp2040_build.sh fails the build if operator new/delete, malloc or sbrk are linked).

extern "C" __attribute__((noinline)) void botlab_mark(int which) { asm volatile("" : : "r"(which) : "memory"); }

namespace {

using namespace botlab;
using namespace botlab::firmware;

constexpr int kWarmupTicks = 220;   // 1 s: synced and driving
constexpr int kMeasuredTicks = 10;  // measured under the simulator

class SimBoard final : public rp2040::Board {
 public:
  uint64_t now_us = 0;
  std::array<double, kNumMotorSlots> position{};  // encoder counts (fractional)
  std::array<float, kNumMotorSlots> duty{};
  uint8_t host[64] = {};
  std::size_t host_len = 0, host_pos = 0;
  uint32_t imu_seq = 0;
  std::size_t written = 0;

  uint64_t time_us() override { return now_us; }
  void read_encoders(std::array<int64_t, kNumMotorSlots>& counts) override {
    for (int m = 0; m < kNumMotorSlots; ++m) {
      position[static_cast<std::size_t>(m)] += 60.0 * duty[static_cast<std::size_t>(m)];  // ~13k counts/s at full duty
      counts[static_cast<std::size_t>(m)] = static_cast<int64_t>(position[static_cast<std::size_t>(m)]);
    }
  }
  bool read_imu(ImuReading& imu) override {
    imu.gyro = {0.0f, 0.0f, 0.0f};
    imu.accel = {0.0f, 0.0f, 9.81f};
    imu.sequence = ++imu_seq;
    return true;
  }
  float battery_volts() override { return 11.1f; }
  void set_duty(const std::array<float, kNumMotorSlots>& d) override { duty = d; }
  std::size_t usb_read(uint8_t* out, std::size_t capacity) override {
    std::size_t n = 0;
    while (host_pos < host_len && n < capacity) out[n++] = host[host_pos++];
    return n;
  }
  std::size_t usb_write(const uint8_t*, std::size_t n) override {
    written += n;
    return n;
  }
  bool load_calibration(CalibrationRecord& record) override {
    record = table2_calibration();
    return true;
  }
};

// Static storage: nothing is allocated.
SimBoard g_board;
CalibrationRecord g_calibration;
bool g_have_calibration = g_board.load_calibration(g_calibration);
Firmware g_firmware(FirmwareParams{}, Geometry{}, g_calibration);
protocol::FirmwareLink g_link(g_firmware);
rp2040::ControlLoop g_loop(g_board, g_firmware, g_link);

void queue_host_bytes(uint64_t host_utime) {
  mbot_lcm_msgs::timestamp_t sync{};
  sync.utime = static_cast<int64_t>(host_utime);
  mbot_lcm_msgs::twist2D_t cmd{};
  cmd.utime = static_cast<int64_t>(host_utime);
  cmd.vx = 0.25f;
  cmd.wz = 0.5f;
  g_board.host_len = protocol::encode_message_frame(protocol::kTopicTimesync, sync, g_board.host, sizeof g_board.host);
  g_board.host_len += protocol::encode_message_frame(protocol::kTopicVelCmd, cmd, g_board.host + g_board.host_len,
                                                     sizeof g_board.host - g_board.host_len);
  g_board.host_pos = 0;
}

void run_ticks(int n) {
  constexpr double dt = 1.0 / 220.0;
  for (int i = 0; i < n; ++i) {
    g_board.now_us += 4545;
    if (g_board.now_us % 500000 < 4545) queue_host_bytes(1700000000000000ULL + g_board.now_us);  // 2 Hz
    g_loop.tick(dt);
  }
}

}  // namespace

int main() {
  queue_host_bytes(1700000000000000ULL);
  run_ticks(kWarmupTicks);
  botlab_mark(1);
  run_ticks(kMeasuredTicks);
  botlab_mark(2);
  const auto& s = g_firmware.status();
  int failures = 0;
  failures += !g_have_calibration;
  failures += !s.calibration_ok;
  failures += s.mode != DriveMode::kBodyVelocity;
  failures += g_board.written == 0;
  failures += !(g_firmware.odometry_pose().x > 0.0);
#ifdef BOTLAB_QEMU_USER
  char line[256];
  const int len = std::snprintf(line, sizeof line, "rp2040 test image: %lld ticks, calibration %s, mode %d, %u telemetry bytes, "
              "odometry x %.3f m -> %s\n",
              static_cast<long long>(s.ticks), s.calibration_ok ? "ok" : s.calibration_error, static_cast<int>(s.mode),
              static_cast<unsigned>(g_board.written),
              static_cast<double>(g_firmware.odometry_pose().x), failures == 0 ? "PASS" : "FAIL");
  botlab_write(line, static_cast<std::size_t>(len < 0 ? 0 : len));
#endif
  return failures;
}
