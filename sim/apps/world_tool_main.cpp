// sim_world_tool: generate a maze world or convert a world file, and write its ground truth.
//   sim_world_tool --world FILE --out STEM          (STEM.map, STEM.png)
//   sim_world_tool --maze [--sim.maze.seed N ...] --out STEM   (also STEM.world)
#include <fstream>
#include <spdlog/spdlog.h>

#include "common/cli.hpp"
#include "common/params.hpp"
#include "sim/maze.hpp"
#include "sim/sim_params.hpp"
#include "sim/world.hpp"

int main(int argc, char** argv) {
  using namespace botlab;
  botlab::cli::App app{"sim_world_tool: generate a maze or load a world, write its ground-truth .map and .png"};
  std::string world_path, out;
  double mpc = 0.05;
  app.add_option("--world", world_path, "a .map or .world file");
  bool make_maze = false;
  app.add_flag("--maze", make_maze, "generate a maze from the sim.maze parameters");
  app.add_option("--out", out, "output stem")->required();
  app.add_option("--meters-per-cell", mpc, "ground-truth cell size for vector worlds");
  sim::SimParams params;
  params::Binder binder(app);
  binder.bind("sim", params, "sim.");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  try {
    if (!binder.apply()) return 0;
    if (world_path.empty() != make_maze) {
      spdlog::error("give exactly one of --world FILE and --maze");
      return 2;
    }
    if (!world_path.empty()) {
      const sim::World world = sim::load_world(world_path);
      sim::save_ground_truth(world, out, mpc);
    } else {
      const sim::Maze maze = sim::Maze::generate(params.maze);
      std::ofstream(out + ".world") << sim::world_to_text(maze.world());
      sim::save_ground_truth(maze.world(), out, mpc);
      spdlog::info("maze {} x {} tiles, {} walls, {} posts", maze.columns(), maze.rows(), maze.world().segments().size(),
                   maze.obstacles_placed());
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  spdlog::info("wrote {}.map and {}.png", out, out);
  return 0;
}
