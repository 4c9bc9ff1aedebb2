#pragma once
// Shared command-line conventions of botlab programs (CLI11).
#include <CLI/CLI.hpp>
#include <string>

#include "common/lcm_url.hpp"

namespace botlab {

/// Adds --lcm-url to `app`; resolve the value with resolve_lcm_url() after parsing.
inline CLI::Option* add_lcm_url_option(CLI::App& app, std::string& url) {
  return app.add_option("--lcm-url", url,
                        std::string("LCM URL (default: $LCM_DEFAULT_URL or ") + kDefaultLcmUrl + ")");
}

}  // namespace botlab
