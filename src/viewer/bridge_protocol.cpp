#include "viewer/bridge_protocol.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace botlab::viewer {

using nlohmann::json;

namespace {
constexpr std::array<std::pair<BridgeType, const char*>, 8> kNames = {{
    {BridgeType::kRequest, "request"},
    {BridgeType::kPublish, "publish"},
    {BridgeType::kResponse, "response"},
    {BridgeType::kSubscribe, "subscribe"},
    {BridgeType::kUnsubscribe, "unsubscribe"},
    {BridgeType::kInit, "init"},
    {BridgeType::kError, "error"},
    {BridgeType::kInvalid, "invalid"},
}};

std::optional<BridgeType> type_from_int(int64_t v) {
  for (const auto& [t, name] : kNames) {
    if (static_cast<int64_t>(t) == v) return t;
  }
  return std::nullopt;
}

std::optional<BridgeType> type_from_name(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const auto& [t, name] : kNames) {
    if (s == name) return t;
  }
  return std::nullopt;
}

BridgeParse fail(std::string error, TypeStyle style = TypeStyle::kInteger) {
  BridgeParse r;
  r.error = std::move(error);
  r.style = style;
  return r;
}
}  // namespace

const char* bridge_type_name(BridgeType type) {
  for (const auto& [t, name] : kNames) {
    if (t == type) return name;
  }
  return "invalid";
}

BridgeParse parse_bridge_message(std::string_view text) {
  json j = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return fail("message is not valid JSON");
  if (!j.is_object()) return fail("message is not a JSON object");
  const auto type_it = j.find("type");
  if (type_it == j.end()) return fail("message has no type");

  BridgeParse r;
  std::optional<BridgeType> type;
  if (type_it->is_number_integer()) {
    r.style = TypeStyle::kInteger;
    type = type_from_int(type_it->get<int64_t>());
  } else if (type_it->is_string()) {
    r.style = TypeStyle::kName;
    type = type_from_name(type_it->get<std::string>());
  } else {
    return fail("type must be an integer or a name");
  }
  if (!type || *type == BridgeType::kInvalid) return fail("unknown message type " + type_it->dump(), r.style);

  BridgeMessage m;
  m.type = *type;
  if (const auto it = j.find("channel"); it != j.end() && !it->is_null()) {
    if (!it->is_string()) return fail("channel must be a string", r.style);
    m.channel = it->get<std::string>();
  }
  if (const auto it = j.find("dtype"); it != j.end() && !it->is_null()) {
    if (!it->is_string()) return fail("dtype must be a string", r.style);
    m.dtype = it->get<std::string>();
  }
  if (const auto it = j.find("as_bytes"); it != j.end() && !it->is_null()) {
    if (it->is_boolean()) {
      m.as_bytes = it->get<bool>();
    } else if (it->is_number_integer()) {
      m.as_bytes = it->get<int64_t>() != 0;
    } else {
      return fail("as_bytes must be a boolean", r.style);
    }
  }
  if (const auto it = j.find("data"); it != j.end()) m.data = *it;

  const bool needs_channel = m.type == BridgeType::kRequest || m.type == BridgeType::kPublish ||
                             m.type == BridgeType::kSubscribe || m.type == BridgeType::kUnsubscribe;
  if (needs_channel && m.channel.empty()) return fail(std::string(bridge_type_name(m.type)) + " needs a channel", r.style);
  if (m.type == BridgeType::kPublish) {
    if (m.dtype.empty() || m.data.is_null()) return fail("publish needs dtype and data", r.style);
    if (m.data.is_string()) {  // "data: the fields as a JSON string"
      json inner = json::parse(m.data.get<std::string>(), nullptr, false);
      if (inner.is_discarded()) return fail("publish data is a string that is not JSON", r.style);
      m.data = std::move(inner);
    }
    if (!m.data.is_object()) return fail("publish data must be a JSON object", r.style);
  }
  r.message = std::move(m);
  return r;
}

std::string encode_bridge_message(const BridgeMessage& msg, TypeStyle style) {
  json j = json::object();
  if (style == TypeStyle::kInteger) {
    j["type"] = static_cast<int>(msg.type);
  } else {
    j["type"] = bridge_type_name(msg.type);
  }
  if (!msg.channel.empty()) j["channel"] = msg.channel;
  if (!msg.dtype.empty()) j["dtype"] = msg.dtype;
  if (msg.type == BridgeType::kRequest || msg.type == BridgeType::kSubscribe) j["as_bytes"] = msg.as_bytes;
  if (!msg.data.is_null()) j["data"] = msg.data;
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string bridge_error(const std::string& text, TypeStyle style) {
  BridgeMessage m;
  m.type = BridgeType::kError;
  m.data = text;
  return encode_bridge_message(m, style);
}

}  // namespace botlab::viewer
