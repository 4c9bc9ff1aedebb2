#include "sim/sim_params.hpp"

namespace botlab::sim {

World world_from_params(const SimParams& params) {
  if (params.world == "maze") {
    return Maze::generate(params.maze).world();
  }
  return load_world(params.world);
}

}  // namespace botlab::sim
