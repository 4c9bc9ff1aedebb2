# botlab_viewer: the live web viewer and MBot Bridge server (README.md beside this file).
find_package(ZLIB REQUIRED)
find_path(BOTLAB_WEBSOCKETPP_INCLUDE websocketpp/server.hpp REQUIRED)  # libwebsocketpp-dev
find_path(BOTLAB_ASIO_INCLUDE asio.hpp REQUIRED)                       # libasio-dev (standalone)

# The I/O-free parts: protocol frames, LCM <-> JSON, map tiles, the server's logic.
botlab_library(botlab_viewer_core
  SOURCES lcm_json.cpp bridge_protocol.cpp map_tiles.cpp bridge_hub.cpp
  PUBLIC_DEPS botlab_common nlohmann_json::nlohmann_json
  PRIVATE_DEPS ZLIB::ZLIB)

# HTTP + WebSocket transport. C++17: websocketpp 0.8.2 does not compile as C++20; its header
# (web_server.hpp) is plain C++17 and includes nothing of websocketpp.
botlab_library(botlab_viewer_web SOURCES web_server.cpp PUBLIC_DEPS Threads::Threads)
set_target_properties(botlab_viewer_web PROPERTIES CXX_STANDARD 17)
target_include_directories(botlab_viewer_web SYSTEM PRIVATE ${BOTLAB_WEBSOCKETPP_INCLUDE} ${BOTLAB_ASIO_INCLUDE})
target_compile_definitions(botlab_viewer_web PRIVATE ASIO_STANDALONE)

botlab_executable(botlab_viewer SOURCES apps/viewer_main.cpp DEPS botlab_viewer_core botlab_viewer_web)
target_compile_definitions(botlab_viewer PRIVATE BOTLAB_REPO_DIR="${PROJECT_SOURCE_DIR}")
