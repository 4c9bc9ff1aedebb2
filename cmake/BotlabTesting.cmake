# botlab_add_test(NAME SOURCES... DEPS ... LABEL unit|integration [TIMEOUT s] [SERIAL])
# Tests live in tests/<area>/ beside the area they test. Label "unit" tests also run under the
# sanitizer build in CI; "integration" tests may start processes and use LCM. SERIAL marks a test
# that runs the stack in real time: ctest runs it alone (RUN_SERIAL), so a parallel test run cannot
# starve its processes of CPU.
include(GoogleTest)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# `cmake --build B --target botlab_unit_tests` builds exactly what `ctest -L unit` runs (the
# sanitizer job in CI builds only that). botlab_unit_test_needs(targets...) adds the programs a
# unit-labelled add_test() runs.
if(NOT TARGET botlab_unit_tests)
  add_custom_target(botlab_unit_tests)
endif()
function(botlab_unit_test_needs)
  add_dependencies(botlab_unit_tests ${ARGN})
endfunction()

# One precompiled header for every test: GoogleTest and the standard headers most tests use,
# parsed once per build (it took 2-3 s of every test file's compile time). Tests include their
# headers as before; the compiler takes these from the .gch.
option(BOTLAB_TEST_PCH "Precompile GoogleTest for the tests" ON)
if(BOTLAB_TEST_PCH AND NOT TARGET botlab_test_pch)
  add_library(botlab_test_pch OBJECT ${PROJECT_SOURCE_DIR}/tests/support/test_pch.cpp)
  target_link_libraries(botlab_test_pch PRIVATE GTest::gtest)
  target_precompile_headers(botlab_test_pch PRIVATE <gtest/gtest.h> <cmath> <string> <vector> <memory> <functional>)
  botlab_target_defaults(botlab_test_pch)
endif()

function(botlab_add_test name)
  cmake_parse_arguments(ARG "SERIAL" "LABEL;TIMEOUT" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_LABEL)
    message(FATAL_ERROR "botlab_add_test(${name}): LABEL unit or integration is required")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  if(ARG_LABEL STREQUAL "unit")
    add_dependencies(botlab_unit_tests ${name})
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # tests/support/
  target_compile_definitions(${name} PRIVATE
    BOTLAB_REPO_DIR="${PROJECT_SOURCE_DIR}"
    BOTLAB_DATA_DIR="${BOTLAB_DATA_DIR}"
    BOTLAB_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  botlab_target_defaults(${name})
  if(BOTLAB_TEST_PCH)
    target_precompile_headers(${name} REUSE_FROM botlab_test_pch)
  endif()
  set(serial_property)
  if(ARG_SERIAL)
    set(serial_property RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(${name}
    PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT} ${serial_property}
    DISCOVERY_TIMEOUT 60)
endfunction()

# botlab_add_benchmark(NAME SOURCES... DEPS ...): a Google Benchmark executable under label "bench".
function(botlab_add_benchmark name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;ARGS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 900)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    BOTLAB_REPO_DIR="${PROJECT_SOURCE_DIR}"
    BOTLAB_DATA_DIR="${BOTLAB_DATA_DIR}")
  botlab_target_defaults(${name})
  add_test(NAME ${name} COMMAND ${name} ${ARG_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS bench TIMEOUT ${ARG_TIMEOUT})
endfunction()
