botlab_add_test(viewer_test
  SOURCES lcm_json_test.cpp bridge_protocol_test.cpp map_tiles_test.cpp bridge_hub_test.cpp
  DEPS botlab_viewer_core
  LABEL unit)

# botlab_viewer as a process, through a protocol client (no browser).
botlab_add_test(viewer_server_test
  SOURCES viewer_server_test.cpp
  DEPS botlab_common botlab_viewer_web nlohmann_json::nlohmann_json
  LABEL integration TIMEOUT 120)
add_dependencies(viewer_server_test botlab_viewer)

# The page in headless Chromium (Debian package chromium, installed by scripts/setup.sh).
botlab_add_test(viewer_browser_test
  SOURCES viewer_browser_test.cpp browser.cpp
  DEPS botlab_common botlab_viz nlohmann_json::nlohmann_json
  LABEL integration TIMEOUT 120)
add_dependencies(viewer_browser_test botlab_viewer)
