# On the robot: the RPLidar driver's codec and assembler, installation, end to end on the simulator.
botlab_add_test(rplidar_codec_test SOURCES rplidar_codec_test.cpp DEPS botlab_rplidar LABEL unit)
botlab_add_test(rplidar_fuzz_test SOURCES rplidar_fuzz_test.cpp DEPS botlab_rplidar LABEL unit)
botlab_add_test(rplidar_config_test SOURCES rplidar_config_test.cpp DEPS botlab_rplidar botlab_common LABEL unit)

add_test(NAME config_accepted_by_rplidar_driver
  COMMAND rplidar_driver --config ${PROJECT_SOURCE_DIR}/config/botlab.yaml --dump-config)
set_tests_properties(config_accepted_by_rplidar_driver PROPERTIES LABELS unit)
botlab_unit_test_needs(rplidar_driver)

botlab_add_test(robot_install_test SOURCES robot_install_test.cpp LABEL integration TIMEOUT 120)
target_compile_definitions(robot_install_test PRIVATE BOTLAB_BUILD_DIR="${PROJECT_BINARY_DIR}"
                                                BOTLAB_CMAKE_COMMAND="${CMAKE_COMMAND}")
botlab_add_test(rplidar_emulator_test SOURCES rplidar_emulator_test.cpp DEPS botlab_sim LABEL unit)
# Real time, about 55 s: runs alone (SERIAL).
botlab_add_test(rplidar_end_to_end_test SOURCES rplidar_end_to_end_test.cpp DEPS botlab_common LABEL integration
  TIMEOUT 150 SERIAL)
