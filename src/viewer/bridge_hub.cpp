#include "viewer/bridge_hub.hpp"

#include <mbot_lcm_msgs/occupancy_grid_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include <chrono>
#include <cmath>

#include "common/lcm_codec.hpp"

namespace botlab::viewer {

using nlohmann::json;

BridgeHub::BridgeHub(BridgeOutput& out, HubOptions options)
    : out_(out), options_(std::move(options)), registry_(LcmTypeRegistry::mbot()), tiler_(options_.tile_size) {}

int64_t BridgeHub::wall_now() const {
  if (options_.wall_clock_utime) return options_.wall_clock_utime();
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

void BridgeHub::on_open(ClientId client) { clients_[client]; }

void BridgeHub::on_close(ClientId client, int64_t /*now_us*/) {
  const auto it = clients_.find(client);
  if (it == clients_.end()) return;
  const bool driving = it->second.driving;
  clients_.erase(it);
  if (driving) {  // the page is gone while it was driving
    publish_stop();
    ++stats_.deadman_stops;
  }
}

void BridgeHub::tick(int64_t now_us) {
  for (auto& [id, c] : clients_) {
    if (c.driving && now_us - c.last_drive_us > options_.deadman_timeout_us) {
      c.driving = false;
      publish_stop();
      ++stats_.deadman_stops;
    }
  }
}

void BridgeHub::stop_all_driving() {
  bool any = false;
  for (auto& [id, c] : clients_) {
    any = any || c.driving;
    c.driving = false;
  }
  if (any) publish_stop();
}

size_t BridgeHub::driving_clients() const {
  size_t n = 0;
  for (const auto& [id, c] : clients_) n += c.driving ? 1 : 0;
  return n;
}

void BridgeHub::publish_stop() {
  mbot_lcm_msgs::twist2D_t zero{};
  zero.utime = wall_now();
  out_.publish(options_.vel_cmd_channel, encode_message(zero));
}

HubStats BridgeHub::stats() const {
  HubStats s = stats_;
  s.clients = clients_.size();
  s.channels = channels_.size();
  return s;
}

bool BridgeHub::send(ClientId id, const Payload& p, bool binary) {
  if (!p) return false;
  if (out_.buffered_bytes(id) > options_.max_buffered_bytes) {
    ++stats_.dropped;
    return false;
  }
  out_.send(id, p, binary);
  ++stats_.sent;
  return true;
}

void BridgeHub::send_error(ClientId id, const Client& c, const std::string& text) {
  ++stats_.client_errors;
  send(id, std::make_shared<const std::string>(bridge_error(text, c.style)), false);
}

Payload BridgeHub::response_json(const std::string& channel, Channel& ch, TypeStyle style, const LcmTypeInfo* type) {
  const int slot = style == TypeStyle::kInteger ? 0 : 1;
  const bool cacheable = type == ch.type;
  if (cacheable && ch.json[slot]) return ch.json[slot];
  if (!type || !ch.bytes) return nullptr;
  auto data = type->to_json(reinterpret_cast<const uint8_t*>(ch.bytes->data()), ch.bytes->size());
  if (!data) return nullptr;
  BridgeMessage m;
  m.type = BridgeType::kResponse;
  m.channel = channel;
  m.dtype = type->name;
  m.data = std::move(*data);
  auto p = std::make_shared<const std::string>(encode_bridge_message(m, style));
  if (cacheable) ch.json[slot] = p;
  return p;
}

void BridgeHub::send_latest(ClientId id, const Client& c, const std::string& channel, Channel& ch, bool as_bytes,
                            bool quiet) {
  if (as_bytes) {
    send(id, ch.bytes, true);
    return;
  }
  const Payload p = response_json(channel, ch, c.style, ch.type);
  if (p) {
    send(id, p, false);
  } else if (!quiet) {
    send_error(id, c, "Can't decode data on channel " + channel + ": unknown type");
  }
}

void BridgeHub::on_lcm(const std::string& channel, const uint8_t* data, size_t size, int64_t now_us) {
  ++stats_.lcm_messages;
  Channel& ch = channels_[channel];
  ch.bytes = std::make_shared<const std::string>(reinterpret_cast<const char*>(data), size);
  ch.json[0].reset();
  ch.json[1].reset();
  ch.received_us = now_us;
  ch.type = registry_.find_by_fingerprint(data, size);

  if (channel == options_.map_channel) {
    if (auto grid = decode_message<mbot_lcm_msgs::occupancy_grid_t>(data, static_cast<int64_t>(size))) {
      if (const auto change = tiler_.update(*grid)) {
        ++stats_.map_updates;
        send_map_update(*change);
      }
    }
  }

  for (auto& [id, c] : clients_) {
    const auto sub = c.subscriptions.find(channel);
    if (sub == c.subscriptions.end()) continue;
    send_latest(id, c, channel, ch, sub->second, /*quiet=*/true);
  }
}

void BridgeHub::send_map_update(const TileChange& change) {
  Payload diff, key;
  for (auto& [id, c] : clients_) {
    if (!c.map_tiles) continue;
    if (c.needs_keyframe || change.keyframe) {
      if (!key) key = std::make_shared<const std::string>(tiler_.encode_keyframe());
      c.needs_keyframe = !send(id, key, true);
    } else if (!change.tiles.empty()) {
      if (!diff) diff = std::make_shared<const std::string>(tiler_.encode(change.tiles, false));
      c.needs_keyframe = !send(id, diff, true);
    }
  }
}

void BridgeHub::on_text(ClientId id, std::string_view text, int64_t now_us) {
  auto it = clients_.find(id);
  if (it == clients_.end()) it = clients_.emplace(id, Client{}).first;
  Client& c = it->second;
  const BridgeParse parsed = parse_bridge_message(text);
  c.style = parsed.style;
  if (!parsed.message) {
    send_error(id, c, "Bad MBot request. " + parsed.error);
    return;
  }
  const BridgeMessage& m = *parsed.message;
  switch (m.type) {
    case BridgeType::kRequest:
      handle_request(id, c, m);
      break;
    case BridgeType::kPublish:
      handle_publish(id, c, m, now_us);
      break;
    case BridgeType::kSubscribe:
      handle_subscribe(id, c, m);
      break;
    case BridgeType::kUnsubscribe:
      if (m.channel == kMapTilesChannel) c.map_tiles = false;
      c.subscriptions.erase(m.channel);
      break;
    case BridgeType::kInit:
      break;
    default:
      send_error(id, c, std::string("Bad MBot request. A client cannot send ") + bridge_type_name(m.type));
  }
}

void BridgeHub::handle_request(ClientId id, Client& c, const BridgeMessage& m) {
  BridgeMessage res;
  res.type = BridgeType::kResponse;
  res.channel = m.channel;
  if (m.channel == "HOSTNAME") {
    res.data = options_.hostname;
    send(id, std::make_shared<const std::string>(encode_bridge_message(res, c.style)), false);
    return;
  }
  if (m.channel == "CHANNELS") {
    res.data = json::array();
    for (const auto& [name, ch] : channels_) {
      res.data.push_back({{"channel", name}, {"dtype", ch.type ? json(ch.type->name) : json(nullptr)}, {"queue_size", 1}});
    }
    send(id, std::make_shared<const std::string>(encode_bridge_message(res, c.style)), false);
    return;
  }
  if (m.channel == kMapTilesChannel) {
    if (!tiler_.has_map()) {
      send_error(id, c, "No data on channel: " + m.channel);
    } else {
      send(id, std::make_shared<const std::string>(tiler_.encode_keyframe()), true);
    }
    return;
  }
  const auto it = channels_.find(m.channel);
  if (it == channels_.end() || !it->second.bytes) {
    send_error(id, c, "No data on channel: " + m.channel);
    return;
  }
  Channel& ch = it->second;
  if (m.as_bytes) {
    send(id, ch.bytes, true);
    return;
  }
  const LcmTypeInfo* type = ch.type;
  if (!type && !m.dtype.empty()) type = registry_.find(m.dtype);
  const Payload p = response_json(m.channel, ch, c.style, type);
  if (!p) {
    send_error(id, c, "Can't decode data on channel " + m.channel);
    return;
  }
  send(id, p, false);
}

void BridgeHub::handle_publish(ClientId id, Client& c, const BridgeMessage& m, int64_t now_us) {
  const LcmTypeInfo* type = registry_.find(m.dtype);
  if (!type) {
    send_error(id, c, "Bad MBot publish. Unknown message type " + m.dtype);
    return;
  }
  std::string error;
  const auto bytes = type->from_json(m.data, wall_now(), &error);
  if (!bytes) {
    send_error(id, c, "Bad MBot publish. Bad data for " + m.dtype + ": " + error);
    return;
  }
  out_.publish(m.channel, *bytes);
  ++stats_.published;
  if (m.channel == options_.vel_cmd_channel && type->name == "twist2D_t") {
    const auto cmd = decode_message<mbot_lcm_msgs::twist2D_t>(bytes->data(), static_cast<int64_t>(bytes->size()));
    const bool moving = cmd && (cmd->vx != 0.0f || cmd->vy != 0.0f || cmd->wz != 0.0f);
    c.driving = moving;
    c.last_drive_us = now_us;
  }
}

void BridgeHub::handle_subscribe(ClientId id, Client& c, const BridgeMessage& m) {
  if (m.channel == kMapTilesChannel) {
    c.map_tiles = true;
    c.needs_keyframe = true;
    if (tiler_.has_map()) {
      c.needs_keyframe = !send(id, std::make_shared<const std::string>(tiler_.encode_keyframe()), true);
    }
    return;
  }
  c.subscriptions[m.channel] = m.as_bytes;
  const auto it = channels_.find(m.channel);
  if (it != channels_.end() && it->second.bytes) send_latest(id, c, m.channel, it->second, m.as_bytes, /*quiet=*/true);
}

}  // namespace botlab::viewer
