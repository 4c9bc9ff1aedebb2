# Every type of package mbot_lcm_msgs (docs/protocol.md §1), field for field.
file(GLOB MBOT_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
botlab_generate_lcmtypes(TARGET botlab_lcmtypes PACKAGE mbot_lcm_msgs FILES ${MBOT_LCM_FILES})
set(BOTLAB_LCM_PYTHON_DIR ${botlab_lcmtypes_PYTHON_DIR} CACHE INTERNAL "Generated Python LCM modules")
