#include "common/lcm_url.hpp"

#include <cstdlib>

namespace botlab {

std::string resolve_lcm_url(const std::string& flag_value) {
  if (!flag_value.empty()) {
    return flag_value;
  }
  if (const char* env = std::getenv("LCM_DEFAULT_URL"); env != nullptr && *env != '\0') {
    return env;
  }
  return kDefaultLcmUrl;
}

}  // namespace botlab
