#pragma once
// Parameters of botlab_viewer (config section "viewer").

#include <string>

namespace botlab::viewer {

struct ViewerParams {
  int port = 5005;                  // HTTP and WebSocket (the MBot Bridge port)
  std::string address = "0.0.0.0";  // listen address; 127.0.0.1 keeps the viewer local
  double deadman_timeout_s = 0.5;   // a driving client silent this long gets a zero MBOT_VEL_CMD
  int tile_size = 32;               // map tile side, cells
  int max_client_buffer_kb = 8192;  // a client with more unsent data than this misses messages

  template <class V>
  void visit(V& v) {
    v("port", port, "HTTP + WebSocket port");
    v("address", address, "listen address");
    v("deadman_timeout_s", deadman_timeout_s, "zero MBOT_VEL_CMD after a driving client is silent this long");
    v("tile_size", tile_size, "map tile side in cells");
    v("max_client_buffer_kb", max_client_buffer_kb, "unsent data per client above which messages are skipped");
  }
};

}  // namespace botlab::viewer
