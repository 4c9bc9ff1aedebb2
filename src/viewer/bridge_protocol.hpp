#pragma once
// Messages of the MBot Bridge protocol (docs/protocol.md): one JSON object per WebSocket text
// frame with `type`, and by type `channel`, `dtype`, `as_bytes` and `data`.
//
// `type` is written in two ways in the wild: as the integer of the protocol's description
// (REQUEST 0, PUBLISH 1, RESPONSE 2, SUBSCRIBE 3, UNSUBSCRIBE 4, ERROR -98) and as the lower-case
// name ("request", "response", ...) that upstream's server and API clients actually send. Both
// parse; replies are written in the style the client used (TypeStyle), so either kind of client
// understands them. `data` may be an object or a string holding JSON; replies carry an object
// (or the error text). Raw-byte replies (as_bytes) are binary frames holding the LCM message.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace botlab::viewer {

enum class BridgeType : int {
  kRequest = 0,
  kPublish = 1,
  kResponse = 2,
  kSubscribe = 3,
  kUnsubscribe = 4,
  kInit = 99,
  kError = -98,
  kInvalid = -99,
};

enum class TypeStyle { kInteger, kName };

struct BridgeMessage {
  BridgeType type = BridgeType::kInvalid;
  std::string channel;
  std::string dtype;
  bool as_bytes = false;
  nlohmann::json data;  // null when absent
};

struct BridgeParse {
  std::optional<BridgeMessage> message;  // nullopt on error
  TypeStyle style = TypeStyle::kInteger;
  std::string error;
};

/// Parses one client frame. Checks what each type needs: REQUEST, SUBSCRIBE, UNSUBSCRIBE and
/// PUBLISH need a channel; PUBLISH also needs dtype and data.
BridgeParse parse_bridge_message(std::string_view text);

/// One frame in the given style. Empty channel/dtype and null data are left out; `as_bytes` is
/// written for REQUEST and SUBSCRIBE.
std::string encode_bridge_message(const BridgeMessage& msg, TypeStyle style);

std::string bridge_error(const std::string& text, TypeStyle style);

const char* bridge_type_name(BridgeType type);

}  // namespace botlab::viewer
