// mbot_sim: the simulated MBot in real time, robot side exactly as on the robot. The emulated
// Pico (the firmware library driving the plant, 220 Hz) sits behind a pseudo-terminal that
// mbot_lcm_serial opens as its --device; the simulator itself publishes what the robot's other
// drivers would: LIDAR (the RPLidar A1 model) and TRUE_POSE. Processes above the bridge cannot
// tell it from the robot. The same SimCore runs the offline mode (make_logs).
// --lidar-pty PATH: the RPLidar A1 is emulated on a second pty instead (sim/rplidar_emulator.hpp),
// so the real rplidar_driver publishes LIDAR, as on the robot.
#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <atomic>
#include <cmath>
#include <optional>
#include <csignal>
#include <spdlog/spdlog.h>
#include <thread>

#include "common/channels.hpp"
#include "common/cli.hpp"
#include "common/lcm_bus.hpp"
#include "common/params.hpp"
#include "common/robot_model.hpp"
#include "common/run_main.hpp"
#include "common/time.hpp"
#include "firmware/control/calibration.hpp"
#include "firmware/protocol/firmware_link.hpp"
#include "sim/firmware_robot.hpp"
#include "sim/pty.hpp"
#include "sim/rplidar_emulator.hpp"
#include "sim/camera_stream.hpp"
#include "vision/vision_pipeline.hpp"
#include "sim/sim_core.hpp"
#include "sim/sim_params.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  using namespace botlab;
  botlab::cli::App app{"mbot_sim: real-time simulated MBot (emulated Pico on a pty, LIDAR and TRUE_POSE on LCM)"};
  std::string url, link_path;
  double duration_s = 0.0;
  std::string lidar_link;
  sim::RplidarEmulatorParams rplidar_params;
  add_lcm_url_option(app, url);
  app.add_option("--lidar-pty", lidar_link,
                 "emulate the RPLidar A1 on a second pty, symlinked here (rplidar_driver --device PATH); "
                 "the simulator then publishes no LIDAR itself");
  app.add_option("--lidar-pty-sample-rate", rplidar_params.sample_rate,
                 "samples per second of the emulated A1 (default 2000, its standard scan)");
  app.add_option("--pty-link", link_path, "also make this path a symlink to the Pico's pty (e.g. /tmp/mbot_lcm)");
  app.add_option("--duration", duration_s, "stop after this many simulated seconds (0 = until SIGINT/SIGTERM)");
  bool camera = false;
  app.add_flag("--camera", camera,
               "render the camera (vision.camera: size, fps) with the world file's cones and blocks on CAMERA_FRAME");
  sim::SimParams sim_params;
  sim::LidarParams lidar_params;
  vision::VisionParams vision_params;  // its camera section: size, rate, JPEG quality
  params::Binder binder(app);
  binder.bind("vision", vision_params, "vision.");
  binder.bind("sim", sim_params, "sim.");
  binder.bind("lidar", lidar_params, "lidar.");
  return run_main(app, argc, argv, "mbot_sim", [&] {
    try {
      if (!binder.apply()) return 0;
    } catch (const params::ParamError& e) {
      spdlog::error("{}", e.what());
      return 2;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    LcmBus bus(resolve_lcm_url(url));
    sim::World world = sim::world_from_params(sim_params);
    const Pose2D start{sim_params.start_x, sim_params.start_y, sim_params.start_theta};
    auto robot = std::make_unique<sim::FirmwareRobot>(sim_params.plant, firmware::FirmwareParams{},
                                                      firmware::table2_calibration(), start,
                                                      static_cast<uint64_t>(sim_params.seed));
    sim::FirmwareRobot* pico = robot.get();
    protocol::FirmwareLink link(pico->firmware());
    // Real time: the clock starts now and each step waits for the wall clock to catch up.
    sim_params.start_utime = now_utime();
    const RobotModel& model = default_robot_model();
    sim::SimCore core(sim_params, lidar_params, std::move(world), std::move(robot), model.lidar_mount,
                      model.footprint_radius);
    sim::PseudoTerminal pty(link_path);
    fmt::print("mbot_sim: Pico on {}{}\n", pty.slave_path(), link_path.empty() ? "" : " (" + link_path + ")");
    std::unique_ptr<sim::PseudoTerminal> lidar_pty;
    std::unique_ptr<sim::RplidarEmulator> rplidar;
    if (!lidar_link.empty()) {
      lidar_pty = std::make_unique<sim::PseudoTerminal>(lidar_link);
      rplidar = std::make_unique<sim::RplidarEmulator>(lidar_params, rplidar_params, model.lidar_mount,
                                                       sim_params.start_utime);
      core.set_lidar_enabled(false);
      fmt::print("mbot_sim: RPLidar A1 on {} ({})\n", lidar_pty->slave_path(), lidar_link);
    }
    std::unique_ptr<sim::CameraStream> camera_stream;
    if (camera) {
      const vision::CameraParams& camera_params = vision_params.camera;
      sim::SceneObjects objects;
      if (sim_params.world != "maze" && !sim_params.world.ends_with(".map")) objects = sim::load_scene_objects(sim_params.world);
      sim::CameraStreamOptions options;
      options.fps = camera_params.fps;
      options.jpeg_quality = camera_params.jpeg_quality;
      camera_stream = std::make_unique<sim::CameraStream>(sim::CameraRenderer(vision::default_camera(camera_params)),
                                                          objects, options, static_cast<uint64_t>(sim_params.seed));
      fmt::print("mbot_sim: camera {}x{} at {} Hz on {} ({} objects)\n", camera_params.width, camera_params.height,
                 camera_params.fps, channels::kCameraFrame, objects.size());
    }
    std::fflush(stdout);

    // SIM_TELEPORT: the robot is picked up and put down elsewhere (the maze explorer's second part).
    std::optional<Pose2D> teleport;
    int64_t teleports_refused = 0;
    bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kSimTeleport,
                                           [&](const mbot_lcm_msgs::pose2D_t& m) { teleport = Pose2D{m.x, m.y, m.theta}; });

    // Simulated time t runs at wall time t: both clocks are read at one instant.
    const int64_t mono_start = monotonic_us() - (now_utime() - sim_params.start_utime);
    uint8_t rx[4096];
    uint8_t tx[protocol::FirmwareLink::kMaxTelemetryBytes];
    int64_t late_steps = 0;
    while (!g_stop) {
      if (duration_s > 0.0 && static_cast<double>(core.now() - sim_params.start_utime) >= duration_s * 1e6) break;
      const int64_t due = mono_start + (core.next_time() - sim_params.start_utime);
      const int64_t wait = due - monotonic_us();
      if (wait > 0) {
        std::this_thread::sleep_for(std::chrono::microseconds(wait));
      } else if (wait < -20000) {
        ++late_steps;  // more than 20 ms behind the wall clock
      }
      // The step first: the firmware's clock then reads the wall clock's time, so a timesync that
      // arrived during the step sets the offset the way the Pico's free-running clock would (to
      // within the step), and commands take effect at the next tick.
      const sim::StepOutput out = core.step();
      for (std::size_t n; (n = pty.read_some(rx, sizeof rx)) > 0;) link.receive(rx, n);
      bus.handle_timeout(0);
      if (teleport) {
        if (core.teleport(*teleport)) {
          spdlog::info("mbot_sim: teleported to ({:.3f}, {:.3f}, {:.1f} deg)", teleport->x, teleport->y,
                       teleport->theta * 180.0 / M_PI);
        } else {
          spdlog::warn("mbot_sim: teleport to ({}, {}, {}) refused: not a free pose ({} refused)", teleport->x,
                       teleport->y, teleport->theta, ++teleports_refused);
        }
        teleport.reset();
      }
      const std::size_t n = link.encode_telemetry(tx, sizeof tx);
      if (n > 0) pty.write_all(tx, n);
      for (const auto& scan : out.scans) bus.publish(channels::kLidar, scan);
      if (rplidar) {
        for (std::size_t m; (m = lidar_pty->read_some(rx, sizeof rx)) > 0;) rplidar->receive(rx, m);
        rplidar->advance(core.now(), [&out](int64_t t) { return interpolate(out.from, out.to, t); }, core.world());
        if (!rplidar->output().empty()) lidar_pty->write_all(rplidar->output().data(), rplidar->output().size());
        rplidar->output().clear();
      }
      if (out.true_pose) bus.publish(channels::kTruePose, *out.true_pose);
      if (camera_stream)
        if (auto frame = camera_stream->advance(out.from, out.to, core.world())) bus.publish(channels::kCameraFrame, *frame);
    }
    const auto& d = link.decoder_stats();
    spdlog::info("mbot_sim: {:.1f} s simulated, {} steps late, {} collisions; from host: {} frames ok, {} dropped, "
                 "{} garbage bytes; to host: {} bytes dropped (no reader)",
                 static_cast<double>(core.now() - sim_params.start_utime) * 1e-6, late_steps, core.collisions(),
                 d.frames_ok, d.frames_dropped(), d.bytes_discarded, pty.bytes_dropped());
    if (rplidar) {
      spdlog::info("mbot_sim: RPLidar: {} requests, {} scans started, {} resets, {} nodes sent, {} bytes dropped (no reader)",
                   rplidar->stats().requests, rplidar->stats().scans_started, rplidar->stats().resets,
                   rplidar->stats().nodes_sent, lidar_pty->bytes_dropped());
    }
    return 0;
  });
}
