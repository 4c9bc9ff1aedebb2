# The one random number generator (common/random.hpp), header-only and free of dependencies: the
# firmware's plant and the simulator use it as SLAM does.
add_library(botlab_random INTERFACE)
target_include_directories(botlab_random INTERFACE ${PROJECT_SOURCE_DIR}/src)

botlab_library(botlab_common
  SOURCES pose2d.cpp pose_buffer.cpp time.cpp cli.cpp run_main.cpp params.cpp lcm_url.cpp lcm_bus.cpp lcm_log.cpp robot_model.cpp
          occupancy_grid.cpp map_file.cpp regular_file.cpp stamp_gate.cpp raycast.cpp grid_crop.cpp distance_transform.cpp
  PUBLIC_DEPS botlab_lcmtypes botlab_random lcm::lcm spdlog::spdlog fmt::fmt Threads::Threads
  PRIVATE_DEPS CLI11::CLI11 yaml-cpp botlab_urdfdom)
target_compile_definitions(botlab_common PRIVATE BOTLAB_REPO_DIR="${PROJECT_SOURCE_DIR}")

# Pictures of grids, paths and particles (OpenCV), kept out of botlab_common so that the
# algorithms do not pull in OpenCV.
botlab_library(botlab_viz
  SOURCES grid_image.cpp
  PUBLIC_DEPS botlab_common botlab_opencv)

botlab_executable(botlab_selfcheck SOURCES apps/selfcheck_main.cpp DEPS botlab_viz)
