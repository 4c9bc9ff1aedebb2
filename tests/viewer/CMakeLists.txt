botlab_add_test(viewer_test
  SOURCES lcm_json_test.cpp bridge_protocol_test.cpp map_tiles_test.cpp bridge_hub_test.cpp
  DEPS botlab_viewer_core
  LABEL unit)
