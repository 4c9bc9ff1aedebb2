// drive_square: sends the robot N times around a 1 m square (counter-clockwise) from where it is.
#include "common/cli.hpp"
#include "common/run_main.hpp"
#include "drive_path_common.hpp"

int main(int argc, char** argv) {
  using namespace botlab;
  botlab::cli::App app{"drive_square: publish an N-loop square path on CONTROLLER_PATH"};
  std::string url;
  add_lcm_url_option(app, url);
  int loops = 4;
  double side = 1.0, timeout_s = 10.0;
  app.add_option("--loops", loops, "times around the square")->check(botlab::cli::Range(1, 1000));
  app.add_option("--side", side, "side length (m)")->check(botlab::cli::Range(0.05, 100.0));
  double finish_timeout_s = 0.0;
  app.add_option("--timeout", timeout_s, "seconds to wait for a pose and the acknowledgement");
  app.add_option("--finish-timeout", finish_timeout_s, "seconds to wait for the robot to drive the path (0 = no limit)");
  return run_main(app, argc, argv, "drive_square", [&] {
    LcmBus bus(resolve_lcm_url(url));
    return motion::drive_path(
        bus, [&](const Pose2D& start) { return motion::square_path(start, side, loops); }, timeout_s, finish_timeout_s);
  });
}
