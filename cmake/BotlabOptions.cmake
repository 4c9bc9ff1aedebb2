# Compiler settings shared by every botlab target.
set(BOTLAB_WARNINGS -Wall -Wextra -Wpedantic)
if(BOTLAB_WERROR)
  list(APPEND BOTLAB_WARNINGS -Werror)
endif()

if(BOTLAB_SANITIZE)
  # -O1 comes after the build type's -O3 and wins: sanitizer builds at -O3 take twice as long to
  # compile (77 s against 36 s for the params test) and the sanitizers check the same code.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Applies botlab's warning flags to one of our own targets (never to generated or third-party code).
function(botlab_target_defaults target)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    return()
  endif()
  target_compile_options(${target} PRIVATE ${BOTLAB_WARNINGS})
endfunction()

# botlab_library(NAME SOURCES... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...] [INCLUDE_ROOT dir])
# One library per concern; headers are included as "<area>/<header>.hpp" relative to INCLUDE_ROOT.
function(botlab_library name)
  cmake_parse_arguments(ARG "" "INCLUDE_ROOT" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT ARG_INCLUDE_ROOT)
    set(ARG_INCLUDE_ROOT ${PROJECT_SOURCE_DIR}/src)
  endif()
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${ARG_INCLUDE_ROOT})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  botlab_target_defaults(${name})
endfunction()

# botlab_executable(NAME SOURCES... DEPS ...): a thin main wired to libraries, installed to bin/.
function(botlab_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  botlab_target_defaults(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
