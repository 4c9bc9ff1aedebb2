# Runs at install time (install(CODE) includes it), so the units name the prefix actually installed
# to: `cmake --install build --prefix P` writes units for P, not for the configure-time prefix.
# In: BOTLAB_UNIT_TEMPLATES (list of *.in), BOTLAB_UNIT_REL_DIR, BOTLAB_BIN_REL_DIR,
# BOTLAB_DATA_REL_DIR (relative to the prefix, or absolute), BOTLAB_UNIT_WORK_DIR.
foreach(var BOTLAB_BIN_REL_DIR BOTLAB_DATA_REL_DIR BOTLAB_UNIT_REL_DIR)
  if(IS_ABSOLUTE "${${var}}")
    set(${var}_ABS "${${var}}")
  else()
    set(${var}_ABS "${CMAKE_INSTALL_PREFIX}/${${var}}")
  endif()
endforeach()
set(BOTLAB_BINDIR "${BOTLAB_BIN_REL_DIR_ABS}")
set(BOTLAB_DATADIR "${BOTLAB_DATA_REL_DIR_ABS}")
# A work directory of this install's own: two installs to different prefixes may run at once
# (the install tests do), and configure_file's temporary files must not collide.
string(MD5 install_id "$ENV{DESTDIR}|${CMAKE_INSTALL_PREFIX}")
string(RANDOM LENGTH 8 unique)
set(BOTLAB_UNIT_WORK_DIR "${BOTLAB_UNIT_WORK_DIR}/${install_id}-${unique}")
file(MAKE_DIRECTORY "${BOTLAB_UNIT_WORK_DIR}")
set(generated)
foreach(template ${BOTLAB_UNIT_TEMPLATES})
  get_filename_component(name "${template}" NAME)
  string(REGEX REPLACE "\\.in$" "" name "${name}")
  configure_file("${template}" "${BOTLAB_UNIT_WORK_DIR}/${name}" @ONLY)
  list(APPEND generated "${BOTLAB_UNIT_WORK_DIR}/${name}")
endforeach()
# DESTDIR (packaging) is prepended to where the files go, never to the paths inside them.
file(INSTALL DESTINATION "$ENV{DESTDIR}${BOTLAB_UNIT_REL_DIR_ABS}" TYPE FILE FILES ${generated})
file(REMOVE_RECURSE "${BOTLAB_UNIT_WORK_DIR}")
