botlab_add_test(planning_test
  SOURCES distance_grid_test.cpp astar_test.cpp frontiers_test.cpp exploration_test.cpp jump_point_search_test.cpp
  DEPS botlab_planning botlab_viz botlab_sim_world
  LABEL unit)
botlab_add_test(movingai_test SOURCES movingai_test.cpp DEPS botlab_planning LABEL unit)
botlab_add_test(movingai_large_test SOURCES movingai_test.cpp DEPS botlab_planning LABEL integration TIMEOUT 600)
target_compile_definitions(movingai_large_test PRIVATE BOTLAB_MOVINGAI_LARGE=1)
botlab_add_test(botlab_astar_cases_test SOURCES botlab_astar_cases_test.cpp DEPS botlab_planning LABEL unit)
botlab_add_test(planning_process_test SOURCES process_test.cpp DEPS botlab_planning LABEL integration TIMEOUT 120)
add_dependencies(planning_process_test motion_planning_server exploration)

# The programs themselves: astar_test must pass all cases; astar_bench must find every problem
# of a scenario optimal (and exit 2 on a malformed file).
add_test(NAME astar_test_all_cases_pass COMMAND astar_test --data-dir ${BOTLAB_DATA_DIR}/botlab_astar)
set_tests_properties(astar_test_all_cases_pass PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "27 of 27 cases passed")
add_test(NAME astar_bench_maze_optimal COMMAND astar_bench -q
  --map ${BOTLAB_DATA_DIR}/movingai/maze-128-128-1.map
  --scen ${BOTLAB_DATA_DIR}/movingai/maze-128-128-1-random-1.scen)
set_tests_properties(astar_bench_maze_optimal PROPERTIES LABELS integration)
add_test(NAME astar_bench_rejects_malformed_scen COMMAND astar_bench
  --map ${BOTLAB_DATA_DIR}/movingai/maze-32-32-2.map
  --scen ${BOTLAB_DATA_DIR}/movingai/maze-32-32-2.map)
set_tests_properties(astar_bench_rejects_malformed_scen PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "astar_bench: .*expected a .version. line first")

botlab_add_benchmark(planning_bench SOURCES planning_bench.cpp DEPS botlab_planning ARGS --benchmark_min_time=0.2)
add_test(NAME astar_test_reports_missing_data COMMAND astar_test --data-dir ${CMAKE_CURRENT_BINARY_DIR}/no-such-dir)
set_tests_properties(astar_test_reports_missing_data PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "astar_test: .*no-such-dir/convex.map: cannot open")
botlab_add_benchmark(frontier_bench SOURCES frontier_bench.cpp DEPS botlab_planning ARGS --benchmark_min_time=0.2)
