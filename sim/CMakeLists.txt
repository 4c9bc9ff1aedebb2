# The simulator: worlds (grid, vector, generated mazes), the RPLidar A1 model, the simulated
# robot and the deterministic offline engine with its real-time (pty) wrapper.
botlab_library(botlab_sim_world
  SOURCES world.cpp maze.cpp lidar.cpp sim_params.cpp
  PUBLIC_DEPS botlab_common botlab_plant
  PRIVATE_DEPS botlab_viz
  INCLUDE_ROOT ${PROJECT_SOURCE_DIR})

# The camera: objects of .world files and the pinhole renderer (AprilTag faces from libapriltag).
botlab_library(botlab_sim_camera
  SOURCES scene_objects.cpp camera_renderer.cpp camera_dataset.cpp camera_stream.cpp
  PUBLIC_DEPS botlab_sim_world botlab_vision_geometry botlab_vision botlab_opencv
  PRIVATE_DEPS PkgConfig::APRILTAG
  INCLUDE_ROOT ${PROJECT_SOURCE_DIR})

botlab_executable(sim_camera_dataset SOURCES apps/camera_dataset_main.cpp DEPS botlab_sim_camera)

botlab_executable(sim_world_tool SOURCES apps/world_tool_main.cpp DEPS botlab_sim_world)

botlab_library(botlab_sim
  SOURCES robot.cpp sim_core.cpp offline.cpp firmware_robot.cpp scenarios.cpp square_figures.cpp pty.cpp
          rplidar_emulator.cpp
  PUBLIC_DEPS botlab_sim_world botlab_motion botlab_firmware botlab_plant botlab_firmware_host botlab_rplidar
  PRIVATE_DEPS botlab_viz
  INCLUDE_ROOT ${PROJECT_SOURCE_DIR})

botlab_executable(make_logs SOURCES apps/make_logs_main.cpp DEPS botlab_sim)
target_compile_definitions(make_logs PRIVATE BOTLAB_DATA_DIR_DEFAULT="${BOTLAB_DATA_DIR}")
botlab_executable(sim_log_plot SOURCES apps/log_plot_main.cpp DEPS botlab_viz)
botlab_executable(square_figures SOURCES apps/square_figures_main.cpp DEPS botlab_sim)
botlab_executable(mbot_sim SOURCES apps/sim_main.cpp DEPS botlab_sim botlab_sim_camera botlab_firmware_link)
botlab_executable(sim_offline SOURCES apps/offline_main.cpp DEPS botlab_sim)
botlab_executable(sim_teleport SOURCES apps/teleport_main.cpp DEPS botlab_sim_world)
