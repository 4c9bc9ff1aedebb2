botlab_add_test(vision_geometry_test SOURCES geometry_test.cpp DEPS botlab_vision_geometry LABEL unit)
botlab_add_test(vision_render_test SOURCES render_test.cpp DEPS botlab_sim_camera LABEL unit)
botlab_add_test(vision_evaluation_test SOURCES evaluation_test.cpp DEPS botlab_vision LABEL unit)
