# Installing botlab on the robot: data files, systemd units and udev rules. Every program is
# installed by botlab_executable() (cmake/BotlabOptions.cmake). Layout under the prefix:
#   bin/                                the programs
#   share/botlab/{config,urdf,lcmtypes,data,models}   what they read (units set BOTLAB_URDF)
#   share/botlab/botlab.default          template for /etc/default/botlab
#   lib/systemd/system/botlab*.{service,target}, lib/udev/rules.d/70-botlab-mbot.rules
set(BOTLAB_SYSTEMD_UNIT_DIR "lib/systemd/system" CACHE STRING
    "where systemd units are installed (relative to the prefix, or absolute)")
set(BOTLAB_UDEV_RULES_DIR "lib/udev/rules.d" CACHE STRING
    "where udev rules are installed (relative to the prefix, or absolute)")
set(botlab_data_dir ${CMAKE_INSTALL_DATADIR}/botlab)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${botlab_data_dir}/config)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/urdf/ DESTINATION ${botlab_data_dir}/urdf)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lcmtypes/ DESTINATION ${botlab_data_dir}/lcmtypes FILES_MATCHING PATTERN "*.lcm")
foreach(optional data models)  # shipped data and detector models, when the tree has them
  if(EXISTS ${PROJECT_SOURCE_DIR}/${optional})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${optional}/ DESTINATION ${botlab_data_dir}/${optional})
  endif()
endforeach()
# The cone and block detector, where the vision unit points BOTLAB_DETECTOR_MODEL.
install(FILES ${PROJECT_SOURCE_DIR}/src/vision/models/detector.onnx DESTINATION ${botlab_data_dir}/models)
install(FILES botlab.default DESTINATION ${botlab_data_dir})
install(FILES udev/70-botlab-mbot.rules DESTINATION ${BOTLAB_UDEV_RULES_DIR})

file(GLOB unit_templates CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/systemd/*.in)
install(CODE "
  set(BOTLAB_UNIT_TEMPLATES \"${unit_templates}\")
  set(BOTLAB_UNIT_REL_DIR \"${BOTLAB_SYSTEMD_UNIT_DIR}\")
  set(BOTLAB_BIN_REL_DIR \"${CMAKE_INSTALL_BINDIR}\")
  set(BOTLAB_DATA_REL_DIR \"${botlab_data_dir}\")
  set(BOTLAB_UNIT_WORK_DIR \"${CMAKE_CURRENT_BINARY_DIR}/units\")
  include(\"${CMAKE_CURRENT_SOURCE_DIR}/install_units.cmake\")
")
