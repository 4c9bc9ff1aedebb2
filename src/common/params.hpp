#pragma once
// Typed parameter sets. Each module declares one struct with its defaults and a visit() that names
// every field:
//
//   struct ActionModelParams {
//     double k1 = 0.02;
//     template <class V> void visit(V& v) { v("k1", k1, "rotational noise"); }
//   };
//
// Nested sets use v.section("name", member). Values come from the defaults, then the module's
// section of a YAML config file, then command-line flags --<key> (dotted for nested sets, e.g.
// --action.k1). Unknown keys and wrong types are ParamErrors that name the key.
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace CLI {
class App;
}
namespace botlab::cli {
class App;
}

namespace botlab::params {

class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One parameter: its dotted key, a pointer to the value it sets, and a help text.
struct Field {
  std::string key;
  std::variant<bool*, int*, int64_t*, double*, std::string*> value;
  std::string help;
};

/// Sets a field from its text form, strictly: "1.5x" is not a number, "yes" is not a bool.
/// Throws ParamError("<context><key>: expected <type>, got '<text>'").
void set_from_string(const Field& field, const std::string& text, const std::string& context = "");

/// The value's text form, as the YAML dump and --help show it.
std::string to_string(const Field& field);

namespace detail {
class Collector {
 public:
  explicit Collector(std::vector<Field>& out, std::string prefix = "") : out_(out), prefix_(std::move(prefix)) {}
  template <class T>
  void operator()(const char* key, T& value, const char* help = "") {
    out_.push_back(Field{prefix_ + key, &value, help});
  }
  void operator()(const char* key, float& value, const char* help = "") = delete;  // use double
  template <class P>
  void section(const char* key, P& params) {
    Collector nested(out_, prefix_ + key + ".");
    params.visit(nested);
  }

 private:
  std::vector<Field>& out_;
  std::string prefix_;
};
}  // namespace detail

/// All fields of a parameter set, flattened to dotted keys.
template <class P>
std::vector<Field> fields_of(P& params) {
  std::vector<Field> out;
  detail::Collector collector(out);
  params.visit(collector);
  return out;
}

/// The names of the top-level sections a botlab config file may hold.
const std::vector<std::string>& known_modules();

/// Applies section `module` of the YAML file at `path` to `fields`. Unknown keys inside the
/// section, unknown top-level sections, wrong types and unreadable files throw ParamError.
/// A file without the section leaves the fields unchanged.
void apply_yaml_file(const std::string& path, const std::string& module, const std::vector<Field>& fields);

/// Same for YAML text (for tests and embedded defaults).
void apply_yaml_text(const std::string& text, const std::string& module, const std::vector<Field>& fields,
                     const std::string& source_name = "<text>");

/// Renders the fields as the YAML section `module` (the effective configuration).
std::string dump_yaml(const std::string& module, const std::vector<Field>& fields);

/// Binds parameter sets to a program's command line (cli::App): adds --config FILE (shared by all bound modules),
/// --dump-config, and one --<key> option per field. Call apply() after app.parse(): it loads the
/// config file, then applies the flags given on the command line, so flags win.
class Binder {
 public:
  explicit Binder(cli::App& app);
  template <class P>
  void bind(const std::string& module, P& params, const std::string& flag_prefix = "") {
    add_module(module, fields_of(params), flag_prefix);
  }
  /// Throws ParamError on a bad file or value. Returns false if --dump-config was given (the
  /// effective configuration has then been printed and the program should exit).
  bool apply();
  const std::string& config_path() const { return config_path_; }

 private:
  struct Module {
    std::string name;
    std::vector<Field> fields;
    std::string flag_prefix;
  };
  void add_module(const std::string& module, std::vector<Field> fields, const std::string& flag_prefix);

  CLI::App& app_;
  std::string config_path_;
  bool dump_ = false;
  std::vector<Module> modules_;
  std::map<std::string, std::string> flag_values_;  // "module\nkey" -> text
};

}  // namespace botlab::params
