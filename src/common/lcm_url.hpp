#pragma once
#include <string>

namespace botlab {

inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

/// The LCM URL to use: the --lcm-url flag if given, else $LCM_DEFAULT_URL, else kDefaultLcmUrl.
std::string resolve_lcm_url(const std::string& flag_value);

}  // namespace botlab
