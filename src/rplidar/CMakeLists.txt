# The SLAMTEC RPLidar A1: its serial protocol (I/O-free codec, both ends), the revolution
# assembler producing LIDAR, and the rplidar_driver program.
botlab_library(botlab_rplidar
  SOURCES protocol.cpp decoder.cpp assembler.cpp
  PUBLIC_DEPS botlab_lcmtypes)

botlab_executable(rplidar_driver SOURCES apps/rplidar_driver_main.cpp DEPS botlab_rplidar botlab_firmware_host)
