# The whole stack in closed loop: the evaluation of a run, and the run itself.
botlab_add_test(closed_loop_eval_test SOURCES closed_loop_eval_test.cpp DEPS botlab_evaluation LABEL unit)
botlab_add_test(explore_system_test SOURCES explore_system_test.cpp DEPS nlohmann_json::nlohmann_json
  LABEL integration TIMEOUT 420 SERIAL)
add_dependencies(explore_system_test mbot_sim mbot_lcm_serial mbot_slam exploration mbot_motion_controller
  sim_world_tool explore_eval)
