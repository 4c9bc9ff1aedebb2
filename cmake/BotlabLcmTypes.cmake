# botlab_generate_lcmtypes(TARGET name PACKAGE pkg FILES a.lcm b.lcm ...)
# Runs lcm-gen at build time: C++ headers into <build>/generated/cpp/<pkg>/, Python modules into
# <build>/generated/python/<pkg>/. Nothing generated is committed.
function(botlab_generate_lcmtypes)
  cmake_parse_arguments(ARG "" "TARGET;PACKAGE" "FILES" ${ARGN})
  set(cpp_dir ${PROJECT_BINARY_DIR}/generated/cpp)
  set(py_dir ${PROJECT_BINARY_DIR}/generated/python)
  set(outputs)
  foreach(lcm_file ${ARG_FILES})
    get_filename_component(abs ${lcm_file} ABSOLUTE)
    get_filename_component(type ${lcm_file} NAME_WE)
    set(hpp ${cpp_dir}/${ARG_PACKAGE}/${type}.hpp)
    set(py ${py_dir}/${ARG_PACKAGE}/${type}.py)
    add_custom_command(
      OUTPUT ${hpp} ${py}
      COMMAND ${LCM_GEN} --cpp --cpp-hpath ${cpp_dir} ${abs}
      COMMAND ${LCM_GEN} --python --ppath ${py_dir} ${abs}
      DEPENDS ${abs}
      COMMENT "lcm-gen ${type}"
      VERBATIM)
    list(APPEND outputs ${hpp} ${py})
  endforeach()
  add_custom_target(${ARG_TARGET}_gen DEPENDS ${outputs})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_gen)
  # SYSTEM: generated code is not held to our warning flags.
  target_include_directories(${ARG_TARGET} SYSTEM INTERFACE ${cpp_dir})
  target_link_libraries(${ARG_TARGET} INTERFACE lcm::lcm)
  set(${ARG_TARGET}_PYTHON_DIR ${py_dir} PARENT_SCOPE)
endfunction()
