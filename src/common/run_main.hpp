#pragma once
// The frame of every botlab program's main: parse the command line, load the configuration, run
// the body; whatever goes wrong is logged (spdlog, on stderr: a program's results go to stdout)
// as "<program>: <what>" with one exit status per kind, so every program fails the same,
// readable way:
//   0    --help, --dump-config, or the body's own 0;
//   105  a usage error (CLI11's status and message);
//   2    a bad configuration file or parameter value;
//   1    an exception escaping the body (the body may return any status of its own).
//
//   int main(int argc, char** argv) {
//     botlab::cli::App app{"drive_square: ..."};
//     botlab::params::Binder binder(app);      // optional
//     ... options ...
//     return botlab::run_main(app, argc, argv, "drive_square", [&] { ...; return 0; }, &binder);
//   }
#include <functional>
#include <optional>
#include <string_view>

namespace botlab {

namespace cli {
class App;
}
namespace params {
class Binder;
}

/// Makes spdlog's default logger write to stderr (run_main and apply_config do it first).
void log_to_stderr();

/// Loads the configuration file and flags into `binder`: nothing when the program goes on, 0 after
/// --dump-config, 2 (logged) for a bad file or value. For mains that cannot wrap their body.
std::optional<int> apply_config(params::Binder& binder, std::string_view program);

/// Runs `body` and returns its exit status; an exception is logged and gives 1.
int run_main(std::string_view program, const std::function<int()>& body);

/// Parses the command line, applies `binder` (when given) and runs `body`, as above.
int run_main(cli::App& app, int argc, const char* const* argv, std::string_view program, const std::function<int()>& body,
             params::Binder* binder = nullptr);

}  // namespace botlab
