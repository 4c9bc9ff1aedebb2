# Every type of package mbot_lcm_msgs (docs/protocol.md §1), field for field.
file(GLOB MBOT_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
botlab_generate_lcmtypes(TARGET botlab_lcmtypes PACKAGE mbot_lcm_msgs FILES ${MBOT_LCM_FILES})
set(BOTLAB_LCM_PYTHON_DIR ${botlab_lcmtypes_PYTHON_DIR} CACHE INTERNAL "Generated Python LCM modules")

# botlab's own types (package botlab_msgs): the camera's frames and vision's robot/map-frame cones.
file(GLOB BOTLAB_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/botlab/*.lcm)
botlab_generate_lcmtypes(TARGET botlab_msgs PACKAGE botlab_msgs FILES ${BOTLAB_LCM_FILES})
