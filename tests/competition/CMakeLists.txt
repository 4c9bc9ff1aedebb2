# Competition scoring (unit), and one small world of each task run whole (label "competition":
# real time, minutes; not part of the unit/integration suites: ctest -L competition).
botlab_add_test(competition_score_test SOURCES score_test.cpp DEPS botlab_competition LABEL unit)

add_test(NAME competition_speed_run_small
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/competition.sh speed-run --out ${CMAKE_BINARY_DIR}/out/competition_speed_run
    --seed 2 --columns 3 --rows 3 --loops 2 --bin ${PROJECT_BINARY_DIR}/bin --lcm-url udpm://239.255.76.67:7801?ttl=0)
add_test(NAME competition_maze_explorer_small
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/competition.sh maze-explorer --out ${CMAKE_BINARY_DIR}/out/competition_maze_explorer
    --seed 2 --columns 3 --rows 3 --openings 0 --exploration-args "--planning.min_distance_to_obstacle 0.15 --scan_time_s 2" --timeout 300 --bin ${PROJECT_BINARY_DIR}/bin --lcm-url udpm://239.255.76.67:7802?ttl=0)
set_tests_properties(competition_speed_run_small competition_maze_explorer_small PROPERTIES
  LABELS competition RUN_SERIAL TRUE TIMEOUT 420)

# A small world of each task, checked from score.json (integration: in CI).
botlab_add_test(competition_system_test SOURCES competition_system_test.cpp DEPS nlohmann_json::nlohmann_json
  LABEL integration TIMEOUT 420 SERIAL)
add_dependencies(competition_system_test mbot_sim mbot_lcm_serial mbot_slam exploration mbot_motion_controller
  sim_world_tool competition_eval slam_reset sim_teleport drive_maze)
