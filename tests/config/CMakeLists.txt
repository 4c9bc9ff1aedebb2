botlab_add_test(config_file_test SOURCES config_file_test.cpp
  DEPS botlab_firmware_host botlab_sim botlab_motion botlab_planning botlab_slam yaml-cpp
  LABEL unit)

# Every program that takes parameters accepts the shipped file as it is.
foreach(program mbot_slam exploration motion_planning_server mbot_motion_controller mbot_lcm_serial
                mbot_firmware_emu mbot_sim astar_test)
  add_test(NAME config_accepted_by_${program}
    COMMAND ${program} --config ${PROJECT_SOURCE_DIR}/config/botlab.yaml --dump-config)
  set_tests_properties(config_accepted_by_${program} PROPERTIES LABELS unit)
endforeach()
