#pragma once
// The command line of botlab programs: a small facade over CLI11, compiled once in cli.cpp.
//
// CLI11 is header-only; including it costs 7-16 s of compile time per translation unit, and every
// program has a main. Programs include this header instead. The API mirrors the part of CLI11 they
// use (add_option / add_flag, ->required(), ->check(...), ->excludes()), so CLI11's documentation
// applies, and parse() replaces CLI11_PARSE:
//
//   botlab::cli::App app{"drive_square: ..."};
//   app.add_option("--loops", loops, "times around")->check(botlab::cli::Range(1, 1000));
//   if (auto exit_code = app.parse(argc, argv)) return *exit_code;
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/lcm_url.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace botlab::cli {

/// A check on an option's value (CLI11's validators, by name).
struct Validator {
  enum class Kind { kRange, kPositive, kNonNegative, kMember, kExistingFile };
  Kind kind;
  double low = 0.0;
  double high = 0.0;
  std::vector<std::string> members;
};

/// low <= value <= high.
inline Validator Range(double low, double high) { return {Validator::Kind::kRange, low, high, {}}; }
/// value > 0.
inline const Validator PositiveNumber{Validator::Kind::kPositive, 0.0, 0.0, {}};
/// value >= 0.
inline const Validator NonNegativeNumber{Validator::Kind::kNonNegative, 0.0, 0.0, {}};
/// value is one of `members`.
inline Validator IsMember(std::vector<std::string> members) {
  return {Validator::Kind::kMember, 0.0, 0.0, std::move(members)};
}
/// value names an existing regular file.
inline const Validator ExistingFile{Validator::Kind::kExistingFile, 0.0, 0.0, {}};

/// One option of an App. Owned by the App; methods chain like CLI11's (opt->required()->check(..)).
class Option {
 public:
  explicit Option(CLI::Option* option) : option_(option) {}
  Option* required();
  Option* check(const Validator& validator);
  Option* excludes(Option* other);
  Option* type_name(const std::string& name);
  Option* group(const std::string& name);
  /// Times the option was given on the command line (after parse()).
  std::size_t count() const;

 private:
  CLI::Option* option_;
};

class App {
 public:
  explicit App(const std::string& description);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  Option* add_option(const std::string& name, int& value, const std::string& help = "");
  Option* add_option(const std::string& name, unsigned& value, const std::string& help = "");
  Option* add_option(const std::string& name, long& value, const std::string& help = "");
  Option* add_option(const std::string& name, unsigned long& value, const std::string& help = "");
  Option* add_option(const std::string& name, long long& value, const std::string& help = "");
  Option* add_option(const std::string& name, unsigned long long& value, const std::string& help = "");
  Option* add_option(const std::string& name, double& value, const std::string& help = "");
  Option* add_option(const std::string& name, float& value, const std::string& help = "");
  Option* add_option(const std::string& name, std::string& value, const std::string& help = "");
  Option* add_option(const std::string& name, std::vector<std::string>& values, const std::string& help = "");
  Option* add_option(const std::string& name, std::vector<double>& values, const std::string& help = "");
  Option* add_option(const std::string& name, std::vector<int>& values, const std::string& help = "");
  /// Left empty unless given.
  Option* add_option(const std::string& name, std::optional<int>& value, const std::string& help = "");
  Option* add_option(const std::string& name, std::optional<double>& value, const std::string& help = "");
  /// value = true when the flag is given.
  Option* add_flag(const std::string& name, bool& value, const std::string& help = "");

  /// Parses the command line. Returns nothing to go on, or the exit code to return from main:
  /// 0 after --help, non-zero (with the error printed) for a bad command line.
  std::optional<int> parse(int argc, const char* const* argv);
  /// The same for a vector of arguments without the program name (for tests).
  std::optional<int> parse(std::vector<std::string> args);

  /// The CLI11 app, for code that includes CLI11 itself (params.cpp).
  CLI::App& cli11();

 private:
  Option* keep(CLI::Option* option);
  std::unique_ptr<CLI::App> app_;
  std::vector<std::unique_ptr<Option>> options_;
};

/// Adds --lcm-url to `app`; resolve the value with resolve_lcm_url() after parsing.
Option* add_lcm_url_option(App& app, std::string& url);

}  // namespace botlab::cli

namespace botlab {
using cli::add_lcm_url_option;
}  // namespace botlab
