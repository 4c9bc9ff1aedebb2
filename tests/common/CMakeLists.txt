botlab_add_test(common_test
  SOURCES pose2d_test.cpp time_test.cpp params_test.cpp cli_test.cpp robot_model_test.cpp map_file_test.cpp
          lcm_log_test.cpp lcm_bus_test.cpp raycast_test.cpp random_test.cpp
          pose_buffer_test.cpp run_main_test.cpp
  DEPS botlab_common CLI11::CLI11
  LABEL unit)
botlab_add_test(viz_test SOURCES grid_image_test.cpp DEPS botlab_viz LABEL unit)
botlab_add_benchmark(common_bench SOURCES common_bench.cpp DEPS botlab_common)
add_test(NAME botlab_selfcheck_runs
  COMMAND botlab_selfcheck --maps ${BOTLAB_DATA_DIR}/botlab_maps --output-dir ${CMAKE_BINARY_DIR}/out/selfcheck)
set_tests_properties(botlab_selfcheck_runs PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "received the same message")
