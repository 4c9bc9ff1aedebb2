#include <benchmark/benchmark.h>

#include <vector>

#include "firmware/control/firmware.hpp"
#include "firmware/plant/plant.hpp"
#include "firmware/plant/rng.hpp"
#include "firmware/protocol/firmware_link.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/topics.hpp"

using namespace botlab;

// One control tick: firmware step in body-velocity mode plus encoding the 7 telemetry frames.
static void BM_ControlTick(benchmark::State& state) {
  firmware::Firmware fw(firmware::FirmwareParams{}, firmware::Geometry{}, firmware::table2_calibration());
  protocol::FirmwareLink link(fw);
  mbot_lcm_msgs::timestamp_t ts{};
  fw.on_timesync(ts);
  mbot_lcm_msgs::twist2D_t cmd{};
  cmd.vx = 0.25f;
  cmd.wz = 0.5f;
  fw.on_body_velocity_command(cmd);
  firmware::HardwareInputs in;
  in.imu.valid = true;
  uint8_t out[protocol::FirmwareLink::kMaxTelemetryBytes];
  int64_t i = 0;
  for (auto _ : state) {
    in.encoder_counts[0] += 16;
    in.encoder_counts[1] -= 15;
    if (++i % 100 == 0) fw.on_timesync(ts), fw.on_body_velocity_command(cmd);
    benchmark::DoNotOptimize(fw.step(in, 1.0 / 220.0));
    benchmark::DoNotOptimize(link.encode_telemetry(out, sizeof out));
  }
}
BENCHMARK(BM_ControlTick);

// The plant over one 220 Hz tick (about 10 sub-steps).
static void BM_PlantTick(benchmark::State& state) {
  plant::Plant p;
  p.set_duty({0.5f, -0.4f, 0.0f});
  for (auto _ : state) {
    p.advance(1.0 / 220.0);
    benchmark::DoNotOptimize(p.hardware_inputs());
  }
}
BENCHMARK(BM_PlantTick);

// Decoder throughput on a realistic Pico stream (the 7 telemetry topics), and on noise.
static void BM_DecoderTelemetryStream(benchmark::State& state) {
  std::vector<uint8_t> stream;
  uint8_t buf[protocol::kMaxFrameBytes];
  for (int k = 0; k < 200; ++k) {
    mbot_lcm_msgs::mbot_imu_t imu{};
    imu.utime = k;
    stream.insert(stream.end(), buf, buf + protocol::encode_message_frame(protocol::kTopicImu, imu, buf, sizeof buf));
    mbot_lcm_msgs::mbot_encoders_t e{};
    stream.insert(stream.end(), buf, buf + protocol::encode_message_frame(protocol::kTopicEncoders, e, buf, sizeof buf));
    mbot_lcm_msgs::pose2D_t p{};
    for (uint16_t t : {protocol::kTopicOdometry}) stream.insert(stream.end(), buf, buf + protocol::encode_message_frame(t, p, buf, sizeof buf));
    mbot_lcm_msgs::twist2D_t tw{};
    stream.insert(stream.end(), buf, buf + protocol::encode_message_frame(protocol::kTopicVel, tw, buf, sizeof buf));
  }
  protocol::FrameDecoder d;
  uint64_t frames = 0;
  for (auto _ : state) d.feed(stream.data(), stream.size(), [&](const protocol::Frame&) { ++frames; });
  benchmark::DoNotOptimize(frames);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * stream.size()));
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DecoderTelemetryStream);

static void BM_DecoderNoise(benchmark::State& state) {
  plant::Rng rng(1);
  std::vector<uint8_t> noise(64 * 1024);
  for (auto& b : noise) b = static_cast<uint8_t>(rng.next_u64());
  protocol::FrameDecoder d;
  for (auto _ : state) d.feed(noise.data(), noise.size(), [](const protocol::Frame&) {});
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * noise.size()));
}
BENCHMARK(BM_DecoderNoise);

BENCHMARK_MAIN();
