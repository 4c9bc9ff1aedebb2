# SLAM: mapping, action and sensor models, particle filter, relocalization (plain classes).
botlab_library(botlab_slam
  SOURCES laser_scan.cpp mapping.cpp action_model.cpp obstacle_distance.cpp sensor_model.cpp
          particle_filter.cpp slam_system.cpp evaluation.cpp
  PUBLIC_DEPS botlab_common)
