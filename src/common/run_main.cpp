#include "common/run_main.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <exception>

#include "common/cli.hpp"
#include "common/params.hpp"

namespace botlab {

void log_to_stderr() {
  static const bool done = [] {
    spdlog::set_default_logger(spdlog::stderr_color_mt("botlab"));
    return true;
  }();
  (void)done;
}

std::optional<int> apply_config(params::Binder& binder, std::string_view program) {
  log_to_stderr();
  try {
    if (!binder.apply()) return 0;  // --dump-config printed the configuration
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", program, e.what());
    return 2;
  }
  return std::nullopt;
}

int run_main(std::string_view program, const std::function<int()>& body) {
  log_to_stderr();
  try {
    return body();
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", program, e.what());
  } catch (...) {
    spdlog::error("{}: unknown error", program);
  }
  return 1;
}

int run_main(cli::App& app, int argc, const char* const* argv, std::string_view program, const std::function<int()>& body,
             params::Binder* binder) {
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  if (binder != nullptr) {
    if (auto exit_code = apply_config(*binder, program)) return *exit_code;
  }
  return run_main(program, body);
}

}  // namespace botlab
