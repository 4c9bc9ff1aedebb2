botlab_add_test(planning_test
  SOURCES distance_grid_test.cpp astar_test.cpp frontiers_test.cpp exploration_test.cpp
  DEPS botlab_planning
  LABEL unit)
botlab_add_test(movingai_test SOURCES movingai_test.cpp DEPS botlab_planning LABEL unit)
botlab_add_test(movingai_large_test SOURCES movingai_test.cpp DEPS botlab_planning LABEL integration TIMEOUT 600)
target_compile_definitions(movingai_large_test PRIVATE BOTLAB_MOVINGAI_LARGE=1)
