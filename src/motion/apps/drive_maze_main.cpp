// drive_maze: sends the robot around a waypoint circuit through a generated maze (the tile
// centres from tile (0,0) through the maze's far corners and back), as the simulator builds it
// from the same sim.maze parameters.
#include "common/cli.hpp"
#include "common/params.hpp"
#include "common/run_main.hpp"
#include "drive_path_common.hpp"
#include "sim/maze.hpp"
#include "sim/sim_params.hpp"

int main(int argc, char** argv) {
  using namespace botlab;
  botlab::cli::App app{"drive_maze: publish a waypoint circuit through the simulator's maze on CONTROLLER_PATH"};
  std::string url;
  add_lcm_url_option(app, url);
  int loops = 1;
  double timeout_s = 10.0;
  app.add_option("--loops", loops, "times around the circuit")->check(botlab::cli::Range(1, 100));
  double finish_timeout_s = 0.0;
  app.add_option("--timeout", timeout_s, "seconds to wait for a pose and the acknowledgement");
  app.add_option("--finish-timeout", finish_timeout_s, "seconds to wait for the robot to drive the path (0 = no limit)");
  sim::SimParams sim_params;
  params::Binder binder(app);
  binder.bind("sim", sim_params);
  return run_main(app, argc, argv, "drive_maze", [&] {
    if (!binder.apply()) return 0;
    const sim::Maze maze = sim::Maze::generate(sim_params.maze);
    std::vector<Point2> waypoints;
    for (int k = 0; k < loops; ++k) {
      const auto c = maze.circuit();
      waypoints.insert(waypoints.end(), c.begin() + 1, c.end());
    }
    LcmBus bus(resolve_lcm_url(url));
    return motion::drive_path(
        bus, [&](const Pose2D& start) { return motion::waypoint_path(start, waypoints); }, timeout_s, finish_timeout_s);
  });
}
