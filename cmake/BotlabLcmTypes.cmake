# botlab_generate_lcmtypes(TARGET name PACKAGE pkg FILES a.lcm b.lcm ...)
# Runs lcm-gen at build time: C++ headers into <build>/generated/cpp/<pkg>/, Python modules into
# <build>/generated/python/<pkg>/. Nothing generated is committed.
function(botlab_generate_lcmtypes)
  cmake_parse_arguments(ARG "" "TARGET;PACKAGE" "FILES" ${ARGN})
  set(cpp_dir ${PROJECT_BINARY_DIR}/generated/cpp)
  set(py_dir ${PROJECT_BINARY_DIR}/generated/python)
  set(outputs)
  set(py_outputs ${py_dir}/${ARG_PACKAGE}/__init__.py)
  set(abs_files)
  foreach(lcm_file ${ARG_FILES})
    get_filename_component(abs ${lcm_file} ABSOLUTE)
    get_filename_component(type ${lcm_file} NAME_WE)
    set(hpp ${cpp_dir}/${ARG_PACKAGE}/${type}.hpp)
    add_custom_command(
      OUTPUT ${hpp}
      COMMAND ${LCM_GEN} --cpp --cpp-hpath ${cpp_dir} ${abs}
      DEPENDS ${abs}
      COMMENT "lcm-gen ${type}"
      VERBATIM)
    list(APPEND outputs ${hpp})
    list(APPEND py_outputs ${py_dir}/${ARG_PACKAGE}/${type}.py)
    list(APPEND abs_files ${abs})
  endforeach()
  # Python in one lcm-gen call: every run rewrites the package's __init__.py, so one call per
  # type run in parallel would interleave their writes and corrupt it.
  add_custom_command(
    OUTPUT ${py_outputs}
    COMMAND ${LCM_GEN} --python --ppath ${py_dir} ${abs_files}
    DEPENDS ${abs_files}
    COMMENT "lcm-gen --python (${ARG_PACKAGE})"
    VERBATIM)
  list(APPEND outputs ${py_outputs})
  add_custom_target(${ARG_TARGET}_gen DEPENDS ${outputs})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_gen)
  # SYSTEM: generated code is not held to our warning flags.
  target_include_directories(${ARG_TARGET} SYSTEM INTERFACE ${cpp_dir})
  target_link_libraries(${ARG_TARGET} INTERFACE lcm::lcm)
  set(${ARG_TARGET}_PYTHON_DIR ${py_dir} PARENT_SCOPE)
endfunction()
