botlab_add_test(firmware_control_test
  SOURCES kinematics_test.cpp calibration_test.cpp pid_test.cpp wheel_controller_test.cpp odometry_test.cpp
          firmware_test.cpp
  DEPS botlab_firmware botlab_common
  LABEL unit)
botlab_add_test(firmware_plant_test
  SOURCES plant_test.cpp closed_loop_test.cpp
  DEPS botlab_plant botlab_common
  LABEL unit)
botlab_add_test(firmware_protocol_test
  SOURCES protocol_test.cpp firmware_link_test.cpp
  DEPS botlab_firmware_link botlab_plant
  LABEL unit)
