# SLAM: mapping, action and sensor models, particle filter, relocalization (plain classes).
botlab_library(botlab_slam
  SOURCES laser_scan.cpp mapping.cpp action_model.cpp obstacle_distance.cpp sensor_model.cpp
          particle_filter.cpp slam_system.cpp slam_runner.cpp slam_node.cpp evaluation.cpp checkpoint.cpp scan_matcher.cpp
          pose_graph.cpp loop_closure.cpp
  PUBLIC_DEPS botlab_common
  PRIVATE_DEPS Ceres::ceres)

# Offline replay of a log through SLAM with its outputs (map, pictures, trajectory, report.json).
botlab_library(botlab_slam_replay
  SOURCES replay.cpp
  PUBLIC_DEPS botlab_slam
  PRIVATE_DEPS botlab_viz nlohmann_json::nlohmann_json)

# The live process's loop: a SlamNode on LCM, checkpoints, the saved map.
botlab_library(botlab_slam_live
  SOURCES live.cpp
  PUBLIC_DEPS botlab_slam botlab_slam_replay)

botlab_executable(mbot_slam SOURCES apps/mbot_slam_main.cpp DEPS botlab_slam botlab_slam_replay botlab_slam_live)
botlab_executable(slam_reset SOURCES apps/slam_reset_main.cpp DEPS botlab_common)
botlab_executable(slam_eval SOURCES apps/slam_eval_main.cpp DEPS botlab_slam botlab_viz nlohmann_json::nlohmann_json)
