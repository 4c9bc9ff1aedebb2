botlab_add_test(firmware_control_test
  SOURCES kinematics_test.cpp calibration_test.cpp pid_test.cpp wheel_controller_test.cpp odometry_test.cpp
          firmware_test.cpp
  DEPS botlab_firmware botlab_common
  LABEL unit)
botlab_add_test(firmware_plant_test
  SOURCES plant_test.cpp closed_loop_test.cpp calibration_routine_test.cpp odometry_plant_test.cpp
  DEPS botlab_plant botlab_common
  LABEL unit)
botlab_add_test(firmware_protocol_test
  SOURCES protocol_test.cpp firmware_link_test.cpp decoder_fuzz_test.cpp
  DEPS botlab_emulated_pico
  LABEL unit)
botlab_add_test(firmware_pico_stream_test SOURCES pico_stream_test.cpp DEPS botlab_pico_stream LABEL unit)
botlab_add_test(firmware_host_test
  SOURCES calibration_file_test.cpp bridge_test.cpp config_test.cpp serial_port_test.cpp
  DEPS botlab_firmware_host
  LABEL unit)

botlab_add_test(firmware_serial_integration_test
  SOURCES serial_integration_test.cpp
  DEPS botlab_plant botlab_common
  LABEL integration TIMEOUT 120)
add_dependencies(firmware_serial_integration_test mbot_firmware_emu mbot_lcm_serial mbot_calibrate)
botlab_add_test(firmware_calibration_integration_test
  SOURCES calibration_integration_test.cpp
  DEPS botlab_firmware_host
  LABEL integration TIMEOUT 180)
add_dependencies(firmware_calibration_integration_test mbot_firmware_emu mbot_lcm_serial mbot_calibrate)

# Benchmarks: one control tick, the plant, and decoder throughput.
botlab_add_benchmark(firmware_bench SOURCES firmware_bench.cpp DEPS botlab_firmware_link botlab_plant)

# Optional libFuzzer target (clang only, not built by default):
#   cmake --build build --target firmware_frame_decoder_fuzzer
#   build/bin/firmware_frame_decoder_fuzzer -max_total_time=60
find_program(BOTLAB_CLANGXX NAMES clang++-14 clang++)
if(BOTLAB_CLANGXX)
  set(_fuzz_out ${PROJECT_BINARY_DIR}/bin/firmware_frame_decoder_fuzzer)
  add_custom_command(
    OUTPUT ${_fuzz_out}
    COMMAND ${BOTLAB_CLANGXX} -std=c++20 -g -O1 -Wall -Wextra -Wpedantic
            -fsanitize=fuzzer,address,undefined
            -I${PROJECT_SOURCE_DIR} -isystem ${PROJECT_BINARY_DIR}/generated/cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/frame_decoder_fuzzer.cpp
            ${PROJECT_SOURCE_DIR}/firmware/protocol/frame.cpp
            ${PROJECT_SOURCE_DIR}/firmware/protocol/messages.cpp
            -o ${_fuzz_out}
    DEPENDS fuzz/frame_decoder_fuzzer.cpp ${PROJECT_SOURCE_DIR}/firmware/protocol/frame.cpp
            ${PROJECT_SOURCE_DIR}/firmware/protocol/messages.cpp botlab_lcmtypes_gen
    COMMENT "libFuzzer target firmware_frame_decoder_fuzzer (clang)"
    VERBATIM)
  add_custom_target(firmware_frame_decoder_fuzzer DEPENDS ${_fuzz_out})
  # ctest -L fuzz: 20 s of fuzzing, zero crashes; skipped unless the fuzzer has been built.
  add_test(NAME firmware_frame_decoder_fuzz
    COMMAND sh -c "[ -x \"$0\" ] || { echo 'fuzzer not built: cmake --build . --target firmware_frame_decoder_fuzzer'; exit 77; }; exec \"$0\" -max_total_time=20 -rss_limit_mb=1024 -print_final_stats=1"
            ${_fuzz_out})
  set_tests_properties(firmware_frame_decoder_fuzz PROPERTIES LABELS fuzz TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()

# The serial link's telemetry rates, asserted as a benchmark only (a loaded machine is slow).
add_test(NAME firmware_serial_rates COMMAND firmware_serial_integration_test
  --gtest_filter=SerialIntegration.VelocityCommandIsFollowedByOdometryAndVel:SerialIntegration.GarbageOnTheLineIsDroppedAndCountedWhileFramesFlow)
set_tests_properties(firmware_serial_rates PROPERTIES LABELS bench ENVIRONMENT BOTLAB_ASSERT_RATES=1 TIMEOUT 180 RUN_SERIAL TRUE)

# The RP2040 cross build (scripts/rp2040_build.sh): the portable firmware + board layer for the
# Cortex-M0+, its text/data/bss, the no-heap/no-exceptions/no-RTTI symbol check and, with qemu-arm
# (qemu-user), the cycles per control tick. Only where the bare-metal toolchain is installed
# (scripts/setup.sh installs it). The pass expression needs the size line and the script's final
# OK line (printed only after every check passed), and the cycle line too when qemu-arm is here.
find_program(BOTLAB_ARM_NONE_EABI_GXX arm-none-eabi-g++)
find_program(BOTLAB_QEMU_ARM qemu-arm)
if(BOTLAB_ARM_NONE_EABI_GXX)
  set(_rp2040_args ${CMAKE_BINARY_DIR}/rp2040)
  set(_rp2040_pass "rp2040 size: text=[0-9]+ data=[0-9]+ bss=[0-9]+ bytes")
  if(BOTLAB_QEMU_ARM)
    list(APPEND _rp2040_args --require-cycles)
    string(APPEND _rp2040_pass ".*firmware cycles per control tick: mean [0-9]+")
  endif()
  string(APPEND _rp2040_pass ".*rp2040_build: OK")
  add_test(NAME firmware_rp2040_build COMMAND ${PROJECT_SOURCE_DIR}/scripts/rp2040_build.sh ${_rp2040_args})
  set_tests_properties(firmware_rp2040_build PROPERTIES LABELS integration TIMEOUT 900 SKIP_RETURN_CODE 77
    PROCESSORS 2  # qemu-arm and the trace reader keep both cores busy: no timing test beside it
    PASS_REGULAR_EXPRESSION "${_rp2040_pass}" FAIL_REGULAR_EXPRESSION "FAIL")
endif()
