// sim_teleport: picks the robot up and puts it down elsewhere in mbot_sim (SIM_TELEPORT), as the
// maze explorer's second part does; the robot is not told. The pose is given (--x --y --theta) or
// drawn (--random: uniform over the free space of the world of --sim.world / --sim.maze.* that is
// reachable from the start pose, --clearance from walls, --seed). Waits until TRUE_POSE shows the robot there, then prints "x y theta" and exits 0;
// exits 1 if the simulator did not move the robot within --timeout s.
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "common/channels.hpp"
#include "common/cli.hpp"
#include "common/conversions.hpp"
#include "common/lcm_bus.hpp"
#include "common/params.hpp"
#include "common/run_main.hpp"
#include "common/time.hpp"
#include "sim/sim_params.hpp"
#include "sim/world.hpp"

int main(int argc, char** argv) {
  using namespace botlab;
  cli::App app{"sim_teleport: move mbot_sim's robot to a given or random free pose (SIM_TELEPORT)"};
  std::string url;
  add_lcm_url_option(app, url);
  std::optional<double> x, y;
  double theta = 0.0, clearance = 0.2, timeout_s = 10.0;
  bool random = false;
  int64_t seed = 1;
  app.add_option("--x", x, "target x (m, world frame)");
  app.add_option("--y", y, "target y (m)");
  app.add_option("--theta", theta, "target heading (rad)");
  app.add_flag("--random", random, "draw a free pose in the world (--sim.world or --sim.maze.*)");
  app.add_option("--seed", seed, "seed of the drawn pose");
  app.add_option("--clearance", clearance, "drawn pose: distance kept from every wall (m)")->check(cli::PositiveNumber);
  app.add_option("--timeout", timeout_s, "seconds to wait for TRUE_POSE to show the robot there")->check(cli::PositiveNumber);
  sim::SimParams sim_params;
  params::Binder binder(app);
  binder.bind("sim", sim_params, "sim.");
  return run_main(app, argc, argv, "sim_teleport", [&] {
    if (!binder.apply()) return 0;
    if (random == (x.has_value() || y.has_value()) || x.has_value() != y.has_value()) {
      spdlog::error("sim_teleport: give --x and --y, or --random");
      return 2;
    }
    Pose2D target{x.value_or(0.0), y.value_or(0.0), theta};
    if (random) {
      const sim::World world = sim::world_from_params(sim_params);
      // Reachable from the simulator's start pose (home), so never inside a closed box.
      const Point2 home{sim_params.start_x, sim_params.start_y};
      const auto drawn = sim::random_free_pose(world, clearance, static_cast<uint64_t>(seed), home);
      if (!drawn) {
        spdlog::error("sim_teleport: the start ({}, {}) has no room of {} m from every wall", home.x, home.y, clearance);
        return 2;
      }
      target = *drawn;
    }
    LcmBus bus(resolve_lcm_url(url));
    std::optional<Pose2D> truth;
    bus.subscribe<mbot_lcm_msgs::pose2D_t>(channels::kTruePose,
                                           [&](const mbot_lcm_msgs::pose2D_t& m) { truth = Pose2D{m.x, m.y, m.theta}; });
    const int64_t deadline = monotonic_us() + static_cast<int64_t>(timeout_s * 1e6);
    int64_t next_send = 0;
    while (monotonic_us() < deadline) {
      if (monotonic_us() >= next_send) {  // again every 0.5 s until the robot is there
        bus.publish(channels::kSimTeleport, to_lcm(target, now_utime()));
        next_send = monotonic_us() + 500'000;
      }
      bus.handle_timeout(50);
      if (truth && distance(*truth, target) < 0.01 && std::abs(angle_diff(truth->theta, target.theta)) < 0.02) {
        std::printf("%.4f %.4f %.4f\n", target.x, target.y, wrap_angle(target.theta));
        return 0;
      }
    }
    spdlog::error("sim_teleport: TRUE_POSE did not show the robot at ({:.3f}, {:.3f}, {:.3f}) within {} s (is mbot_sim "
                  "running on this LCM URL, and is the pose free?)",
                  target.x, target.y, target.theta, timeout_s);
    return 1;
  });
}
