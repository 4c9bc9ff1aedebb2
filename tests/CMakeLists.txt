add_subdirectory(lcmtypes)
add_subdirectory(common)
foreach(area firmware slam planning motion vision sim competition logtools config system faults robot viewer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

add_test(NAME botlab_main_job
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/run_main.sh)
set_tests_properties(botlab_main_job PROPERTIES LABELS integration
  ENVIRONMENT "BOTLAB_OUT=${CMAKE_BINARY_DIR}/out/main_job"
  PASS_REGULAR_EXPRESSION "estimate +pose error vs reference")
