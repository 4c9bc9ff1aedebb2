botlab_add_test(motion_controller_test SOURCES carrot_controller_test.cpp motion_node_test.cpp safety_layer_test.cpp blind_ring_memory_test.cpp DEPS botlab_motion LABEL unit)
botlab_add_test(motion_process_test SOURCES motion_process_test.cpp DEPS botlab_motion LABEL integration TIMEOUT 90)
# The controller's MBOT_VEL_CMD rate, asserted as a benchmark only (a loaded machine is slow).
add_test(NAME motion_process_rates COMMAND motion_process_test --gtest_filter=MotionProcess.ControllerContract)
set_tests_properties(motion_process_rates PROPERTIES LABELS bench ENVIRONMENT BOTLAB_ASSERT_RATES=1 TIMEOUT 90 RUN_SERIAL TRUE)
