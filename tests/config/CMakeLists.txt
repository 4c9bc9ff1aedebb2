botlab_add_test(config_file_test SOURCES config_file_test.cpp
  DEPS botlab_firmware_host botlab_sim botlab_motion botlab_planning botlab_slam botlab_vision yaml-cpp
  LABEL unit)

# Every program that takes parameters accepts the shipped file as it is.
foreach(program mbot_slam exploration motion_planning_server mbot_motion_controller mbot_lcm_serial
                mbot_firmware_emu mbot_sim mbot_vision astar_test)
  add_test(NAME config_accepted_by_${program}
    COMMAND ${program} --config ${PROJECT_SOURCE_DIR}/config/botlab.yaml --dump-config)
  set_tests_properties(config_accepted_by_${program} PROPERTIES LABELS unit)
  botlab_unit_test_needs(${program})
endforeach()

# scripts/explore_sim.sh's closed-loop settings (config/closed_loop.yaml) reach each program; SLAM
# keeps the offline defaults there (one set of values).
foreach(pair "mbot_slam|likelihood_scale: 0.01\n *localization_likelihood_scale"
             "exploration|min_distance_to_obstacle: 0.15\n"
             "mbot_motion_controller|lookahead: 0.12\n[^@]*position_tolerance: 0.015\n")
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 program)
  list(GET pair 1 expected)
  add_test(NAME closed_loop_config_reaches_${program}
    COMMAND ${program} --config ${PROJECT_SOURCE_DIR}/config/closed_loop.yaml --dump-config)
  set_tests_properties(closed_loop_config_reaches_${program} PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "${expected}")
  botlab_unit_test_needs(${program})
endforeach()
