# Fault injection: each test here feeds one kind of hostile input (extreme stamps, special files,
# absurd map headers, fake serial headers, clock jumps, implausible values, malformed LCM) and
# checks the fault is refused and counted. In-process tests are "unit" (they also run under
# ASan + UBSan in CI); tests that start the programs are "integration" (udpm ports 7900-7949).
botlab_add_test(faults_unit_test
  SOURCES utime_overflow_test.cpp map_file_faults_test.cpp serial_resync_test.cpp clock_jump_test.cpp
          plausibility_test.cpp lcm_bus_faults_test.cpp path_sender_test.cpp checkpoint_test.cpp
  DEPS botlab_motion slam_test_support botlab_planning botlab_sim_world botlab_firmware_host
  LABEL unit TIMEOUT 120)

botlab_add_test(faults_process_test
  SOURCES signal_exit_test.cpp process_faults_test.cpp
  DEPS botlab_common
  LABEL integration TIMEOUT 120)
add_dependencies(faults_process_test mbot_slam motion_planning_server exploration mbot_motion_controller
  drive_square drive_maze mbot_sim slam_eval sim_offline astar_test)

# The LCM fuzzer against the programs: 10^4 messages per program here, 10^6 under `ctest -L fuzz`.
botlab_add_test(faults_lcm_fuzz_test
  SOURCES lcm_fuzz_test.cpp
  DEPS botlab_common
  LABEL integration TIMEOUT 120)
add_dependencies(faults_lcm_fuzz_test mbot_slam motion_planning_server exploration mbot_motion_controller
  mbot_lcm_serial)
add_test(NAME faults_lcm_fuzz_1e6 COMMAND faults_lcm_fuzz_test)
set_tests_properties(faults_lcm_fuzz_1e6 PROPERTIES LABELS fuzz TIMEOUT 3600
  ENVIRONMENT BOTLAB_FUZZ_MESSAGES=1000000)

# Recovery in a live run: SLAM, controller and bridge killed with SIGKILL while the robot drives
# (real time, alone: SERIAL; udpm port 7941).
botlab_add_test(faults_recovery_test
  SOURCES recovery_process_test.cpp
  DEPS botlab_common
  LABEL integration TIMEOUT 240 SERIAL)
add_dependencies(faults_recovery_test mbot_sim mbot_lcm_serial mbot_slam mbot_motion_controller drive_square)
