botlab_add_test(lcmtypes_test SOURCES fingerprint_test.cpp DEPS botlab_lcmtypes LABEL unit)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME lcmtypes_python_fingerprints
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_fingerprints.py
            ${BOTLAB_LCM_PYTHON_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/fingerprints.txt)
  set_tests_properties(lcmtypes_python_fingerprints PROPERTIES LABELS unit)
  botlab_unit_test_needs(botlab_lcmtypes_gen)
endif()
