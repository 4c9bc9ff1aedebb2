add_library(slam_test_support STATIC synthetic_world.cpp)
target_include_directories(slam_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slam_test_support PUBLIC botlab_slam)
botlab_target_defaults(slam_test_support)

botlab_add_test(slam_test
  SOURCES mapping_test.cpp action_model_test.cpp sensor_model_test.cpp particle_filter_test.cpp
          slam_system_test.cpp slam_runner_reset_test.cpp slam_node_test.cpp evaluation_test.cpp scan_matcher_test.cpp
          pose_graph_test.cpp
  DEPS slam_test_support
  LABEL unit)

botlab_add_test(slam_replay_test SOURCES replay_test.cpp DEPS slam_test_support botlab_slam_replay nlohmann_json::nlohmann_json LABEL unit)

botlab_add_test(slam_logs_test SOURCES slam_logs_test.cpp DEPS nlohmann_json::nlohmann_json LABEL integration TIMEOUT 600)
add_dependencies(slam_logs_test mbot_slam slam_eval carmen2lcm)

botlab_add_benchmark(slam_bench SOURCES slam_bench.cpp DEPS slam_test_support)
botlab_add_test(slam_process_test SOURCES slam_process_test.cpp DEPS slam_test_support nlohmann_json::nlohmann_json LABEL integration TIMEOUT 300)
add_dependencies(slam_process_test mbot_slam)

# Full SLAM at defaults through a simulated 41 m building (tests/slam/slam_building_test.cpp).
botlab_add_test(slam_building_test SOURCES slam_building_test.cpp DEPS botlab_sim botlab_slam LABEL integration TIMEOUT 600)
