# firmware: the MBot Classic motor board's control logic (portable), its serial protocol, the
# motor/encoder/IMU plant, and the host programs around them (emulator, serial bridge, calibration).

# The Pico's control logic: no OS calls, no heap in the loop, plain numbers in.
botlab_library(botlab_firmware
  SOURCES control/kinematics.cpp control/pid.cpp control/calibration.cpp control/line_fit.cpp
          control/wheel_controller.cpp control/odometry.cpp control/firmware.cpp
  PUBLIC_DEPS botlab_lcmtypes
  INCLUDE_ROOT ${PROJECT_SOURCE_DIR})

# Motors, wheels, encoders and IMU of the MBot Classic (also used by sim/).
botlab_library(botlab_plant
  SOURCES plant/rng.cpp plant/plant.cpp
  PUBLIC_DEPS botlab_firmware
  INCLUDE_ROOT ${PROJECT_SOURCE_DIR})

# Pico <-> host serial framing and payload packing (portable).
botlab_library(botlab_serial_protocol
  SOURCES protocol/frame.cpp protocol/messages.cpp
  PUBLIC_DEPS botlab_lcmtypes
  INCLUDE_ROOT ${PROJECT_SOURCE_DIR})

# The firmware on a byte stream (what the emulator and an in-process simulator run).
botlab_library(botlab_firmware_link
  SOURCES protocol/firmware_link.cpp
  PUBLIC_DEPS botlab_firmware botlab_serial_protocol
  INCLUDE_ROOT ${PROJECT_SOURCE_DIR})
