# Motion control: the report's carrot follower (II.B) and the mbot_motion_controller process.
botlab_library(botlab_motion
  SOURCES carrot_controller.cpp motion_node.cpp paths.cpp path_sender.cpp safety_layer.cpp blind_ring_memory.cpp stuck_detector.cpp
  PUBLIC_DEPS botlab_common)

botlab_executable(mbot_motion_controller SOURCES apps/motion_controller_main.cpp DEPS botlab_motion)
botlab_executable(drive_square SOURCES apps/drive_square_main.cpp DEPS botlab_motion)
botlab_executable(drive_maze SOURCES apps/drive_maze_main.cpp DEPS botlab_motion botlab_sim_world)
