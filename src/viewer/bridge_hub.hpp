#pragma once
// The MBot Bridge server's logic, without sockets: clients come and go, send protocol frames, and
// LCM messages arrive; the hub answers through a BridgeOutput (the WebSocket transport in the
// program, a recorder in tests). Time is passed in (monotonic µs), so tests drive it.
//
// - REQUEST: the latest message of a channel, as JSON (RESPONSE) or as the raw LCM bytes in a
//   binary frame (as_bytes). "HOSTNAME" and "CHANNELS" answer the host name and the channels seen.
// - SUBSCRIBE: every later message of the channel (JSON or bytes), starting with the latest one.
//   The channel BOTLAB_MAP_TILES (a botlab extension) carries the SLAM map as tile frames
//   (viewer/map_tiles.hpp): a keyframe first, then only the changed tiles.
// - PUBLISH: the JSON fields are encoded as `dtype` and published on LCM.
// - Dead man: a client that published a non-zero MBOT_VEL_CMD and then neither sends another
//   within the timeout nor stays connected gets a zero command published on its behalf.
// - Back-pressure: a client whose send buffer is over the limit misses messages (counted); one
//   that misses a map diff gets a keyframe once it has caught up. Memory stays bounded.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "viewer/bridge_protocol.hpp"
#include "viewer/lcm_json.hpp"
#include "viewer/map_tiles.hpp"

namespace botlab::viewer {

using ClientId = uint64_t;
using Payload = std::shared_ptr<const std::string>;

class BridgeOutput {
 public:
  virtual ~BridgeOutput() = default;
  virtual void send(ClientId client, const Payload& payload, bool binary) = 0;
  /// Bytes queued for the client and not yet written to its socket.
  virtual size_t buffered_bytes(ClientId client) const = 0;
  virtual void publish(const std::string& channel, const std::vector<uint8_t>& data) = 0;
};

struct HubOptions {
  int64_t deadman_timeout_us = 500'000;
  size_t max_buffered_bytes = 8u << 20;
  int tile_size = 32;
  std::string hostname;
  std::string vel_cmd_channel = "MBOT_VEL_CMD";
  std::string map_channel = "SLAM_MAP";
  std::function<int64_t()> wall_clock_utime;  // utime stamped on published messages; default: system clock
};

inline constexpr const char* kMapTilesChannel = "BOTLAB_MAP_TILES";

struct HubStats {
  int64_t lcm_messages = 0;
  int64_t sent = 0;
  int64_t dropped = 0;          // not sent because the client's buffer was full
  int64_t published = 0;        // PUBLISH requests put on LCM
  int64_t deadman_stops = 0;    // zero commands published by the dead man
  int64_t client_errors = 0;    // ERROR replies
  int64_t map_updates = 0;
  size_t clients = 0;
  size_t channels = 0;
};

class BridgeHub {
 public:
  BridgeHub(BridgeOutput& out, HubOptions options);

  void on_open(ClientId client);
  void on_close(ClientId client, int64_t now_us);
  void on_text(ClientId client, std::string_view text, int64_t now_us);
  void on_lcm(const std::string& channel, const uint8_t* data, size_t size, int64_t now_us);
  /// Runs the dead man; call it often (every 50 ms or so).
  void tick(int64_t now_us);
  /// Stops every robot a client is driving (at exit).
  void stop_all_driving();

  HubStats stats() const;
  /// Clients currently driving (published a non-zero MBOT_VEL_CMD not yet stopped).
  size_t driving_clients() const;

 private:
  struct Channel {
    Payload bytes;
    const LcmTypeInfo* type = nullptr;
    Payload json[2];  // RESPONSE frames per TypeStyle, built on first use
    int64_t received_us = 0;
  };
  struct Client {
    TypeStyle style = TypeStyle::kInteger;
    std::map<std::string, bool> subscriptions;  // channel -> as_bytes
    bool map_tiles = false;
    bool needs_keyframe = false;
    bool driving = false;
    int64_t last_drive_us = 0;
  };

  void handle_request(ClientId id, Client& c, const BridgeMessage& m);
  void handle_publish(ClientId id, Client& c, const BridgeMessage& m, int64_t now_us);
  void handle_subscribe(ClientId id, Client& c, const BridgeMessage& m);
  void send_latest(ClientId id, const Client& c, const std::string& channel, Channel& ch, bool as_bytes, bool quiet);
  void send_map_update(const TileChange& change);
  bool send(ClientId id, const Payload& p, bool binary);
  void send_error(ClientId id, const Client& c, const std::string& text);
  Payload response_json(const std::string& channel, Channel& ch, TypeStyle style, const LcmTypeInfo* type);
  void publish_stop();
  int64_t wall_now() const;

  BridgeOutput& out_;
  HubOptions options_;
  const LcmTypeRegistry& registry_;
  std::map<ClientId, Client> clients_;
  std::map<std::string, Channel> channels_;
  MapTiler tiler_;
  HubStats stats_;
};

}  // namespace botlab::viewer
