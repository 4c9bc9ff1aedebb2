# firmware: the MBot Classic motor board's control logic (portable), its serial protocol, the
# motor/encoder/IMU plant, and the host programs around them (emulator, serial bridge, calibration).

# The Pico's control logic: no OS calls, no heap in the loop, plain numbers in.
botlab_library(botlab_firmware
  SOURCES control/kinematics.cpp control/pid.cpp control/calibration.cpp control/line_fit.cpp
          control/wheel_controller.cpp control/odometry.cpp control/firmware.cpp
          control/calibration_routine.cpp
  PUBLIC_DEPS botlab_lcmtypes
  INCLUDE_ROOT ${PROJECT_SOURCE_DIR})

# Motors, wheels, encoders and IMU of the MBot Classic (also used by sim/).
botlab_library(botlab_plant
  SOURCES plant/rng.cpp plant/plant.cpp
  PUBLIC_DEPS botlab_firmware botlab_random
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

# The whole emulated board (firmware + plant + link), header-only: what the emulator and the
# simulator run.
add_library(botlab_emulated_pico INTERFACE)
target_include_directories(botlab_emulated_pico INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(botlab_emulated_pico INTERFACE botlab_firmware_link botlab_plant)

# The emulated board on a byte stream, one control period at a time (mbot_firmware_emu's pump).
botlab_library(botlab_pico_stream
  SOURCES emu/pico_stream.cpp
  PUBLIC_DEPS botlab_emulated_pico fmt::fmt
  INCLUDE_ROOT ${PROJECT_SOURCE_DIR})

# Host side: calibration files, the serial device and pseudo-terminal, the bridge logic.
botlab_library(botlab_firmware_host
  SOURCES host/calibration_file.cpp host/serial_port.cpp host/bridge.cpp
  PUBLIC_DEPS botlab_emulated_pico botlab_firmware_link botlab_plant botlab_common
  PRIVATE_DEPS yaml-cpp
  INCLUDE_ROOT ${PROJECT_SOURCE_DIR})

# Programs.
botlab_executable(mbot_firmware_emu SOURCES apps/firmware_emu_main.cpp DEPS botlab_firmware_host botlab_pico_stream)
botlab_executable(mbot_lcm_serial SOURCES apps/lcm_serial_main.cpp DEPS botlab_firmware_host)
botlab_executable(mbot_calibrate SOURCES apps/calibrate_main.cpp DEPS botlab_firmware_host)
