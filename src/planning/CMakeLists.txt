# Planning: obstacle distance grid, A* (botlab and Moving AI modes), frontiers, exploration.
botlab_library(botlab_planning
  SOURCES obstacle_distance_grid.cpp grid_search.cpp astar.cpp astar_cases.cpp movingai.cpp jump_point_search.cpp frontiers.cpp exploration.cpp
  PUBLIC_DEPS botlab_common)

botlab_executable(astar_test SOURCES apps/astar_test_main.cpp DEPS botlab_planning)
botlab_executable(astar_bench SOURCES apps/astar_bench_main.cpp DEPS botlab_planning)
botlab_executable(motion_planning_server SOURCES apps/motion_planning_server_main.cpp DEPS botlab_planning)
botlab_executable(exploration SOURCES apps/exploration_main.cpp DEPS botlab_planning)
target_compile_definitions(astar_test PRIVATE BOTLAB_DEFAULT_DATA_DIR="${BOTLAB_DATA_DIR}")
