#include "common/cli.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>

#include "common/lcm_url.hpp"

namespace botlab::cli {

Option* Option::required() {
  option_->required();
  return this;
}

Option* Option::check(const Validator& validator) {
  switch (validator.kind) {
    case Validator::Kind::kRange:
      option_->check(CLI::Range(validator.low, validator.high));
      break;
    case Validator::Kind::kPositive:
      option_->check(CLI::PositiveNumber);
      break;
    case Validator::Kind::kNonNegative:
      option_->check(CLI::NonNegativeNumber);
      break;
    case Validator::Kind::kMember:
      option_->check(CLI::IsMember(validator.members));
      break;
    case Validator::Kind::kExistingFile:
      option_->check(CLI::ExistingFile);
      break;
  }
  return this;
}

Option* Option::excludes(Option* other) {
  option_->excludes(other->option_);
  return this;
}

Option* Option::type_name(const std::string& name) {
  option_->type_name(name);
  return this;
}

Option* Option::group(const std::string& name) {
  option_->group(name);
  return this;
}

std::size_t Option::count() const { return option_->count(); }

App::App(const std::string& description) : app_(std::make_unique<CLI::App>(description)) {}
App::~App() = default;

Option* App::keep(CLI::Option* option) {
  options_.push_back(std::make_unique<Option>(option));
  return options_.back().get();
}

Option* App::add_option(const std::string& name, int& value, const std::string& help) {
  return keep(app_->add_option(name, value, help));
}
Option* App::add_option(const std::string& name, unsigned& value, const std::string& help) {
  return keep(app_->add_option(name, value, help));
}
Option* App::add_option(const std::string& name, long& value, const std::string& help) {
  return keep(app_->add_option(name, value, help));
}
Option* App::add_option(const std::string& name, unsigned long& value, const std::string& help) {
  return keep(app_->add_option(name, value, help));
}
Option* App::add_option(const std::string& name, long long& value, const std::string& help) {
  return keep(app_->add_option(name, value, help));
}
Option* App::add_option(const std::string& name, unsigned long long& value, const std::string& help) {
  return keep(app_->add_option(name, value, help));
}
Option* App::add_option(const std::string& name, double& value, const std::string& help) {
  return keep(app_->add_option(name, value, help));
}
Option* App::add_option(const std::string& name, float& value, const std::string& help) {
  return keep(app_->add_option(name, value, help));
}
Option* App::add_option(const std::string& name, std::string& value, const std::string& help) {
  return keep(app_->add_option(name, value, help));
}
Option* App::add_option(const std::string& name, std::vector<std::string>& values, const std::string& help) {
  return keep(app_->add_option(name, values, help));
}
Option* App::add_option(const std::string& name, std::vector<double>& values, const std::string& help) {
  return keep(app_->add_option(name, values, help));
}
Option* App::add_option(const std::string& name, std::vector<int>& values, const std::string& help) {
  return keep(app_->add_option(name, values, help));
}
Option* App::add_option(const std::string& name, std::optional<int>& value, const std::string& help) {
  return keep(app_->add_option(name, value, help));
}
Option* App::add_option(const std::string& name, std::optional<double>& value, const std::string& help) {
  return keep(app_->add_option(name, value, help));
}
Option* App::add_flag(const std::string& name, bool& value, const std::string& help) {
  return keep(app_->add_flag(name, value, help));
}

std::optional<int> App::parse(int argc, const char* const* argv) {
  try {
    app_->parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app_->exit(e);
  }
  return std::nullopt;
}

std::optional<int> App::parse(std::vector<std::string> args) {
  // CLI11 takes a reversed vector (it pops arguments from the back).
  std::reverse(args.begin(), args.end());
  try {
    app_->parse(args);
  } catch (const CLI::ParseError& e) {
    return app_->exit(e);
  }
  return std::nullopt;
}

CLI::App& App::cli11() { return *app_; }

Option* add_lcm_url_option(App& app, std::string& url) {
  return app.add_option("--lcm-url", url,
                        std::string("LCM URL (default: $LCM_DEFAULT_URL or ") + kDefaultLcmUrl + ")");
}

}  // namespace botlab::cli
