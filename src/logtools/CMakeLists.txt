# Log tools: CARMEN -> LCM conversion and LCM log statistics.
botlab_library(botlab_logtools
  SOURCES carmen.cpp log_stats.cpp odometry_drift.cpp
  PUBLIC_DEPS botlab_common
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
botlab_executable(carmen2lcm SOURCES apps/carmen2lcm_main.cpp DEPS botlab_logtools)
botlab_executable(log_info SOURCES apps/log_info_main.cpp DEPS botlab_logtools)
botlab_executable(carmen_drift SOURCES apps/carmen_drift_main.cpp DEPS botlab_logtools)
