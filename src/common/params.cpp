#include "common/params.hpp"

#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <set>
#include <sstream>

#include "common/cli.hpp"

namespace botlab::params {
namespace {

template <class T>
bool parse_integer(const std::string& text, T& out) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end && !text.empty();
}

bool parse_double(const std::string& text, double& out) {
  if (text.empty()) {
    return false;
  }
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

std::string type_name(const Field& field) {
  return std::visit(
      [](auto* p) -> std::string {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, bool>) return "a boolean (true/false)";
        if constexpr (std::is_same_v<T, int> || std::is_same_v<T, int64_t>) return "an integer";
        if constexpr (std::is_same_v<T, double>) return "a finite number";
        if constexpr (std::is_same_v<T, std::string>) return "a string";
      },
      field.value);
}

// Flattens a YAML map into dotted keys; sequences and nulls are reported as they are.
void flatten(const YAML::Node& node, const std::string& prefix, std::vector<std::pair<std::string, YAML::Node>>& out) {
  for (const auto& kv : node) {
    const std::string key = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      flatten(kv.second, key + ".", out);
    } else {
      out.emplace_back(key, kv.second);
    }
  }
}

void apply_node(const YAML::Node& root, const std::string& module, const std::vector<Field>& fields,
                const std::string& source) {
  if (!root || root.IsNull()) {
    return;  // an empty file changes nothing
  }
  if (!root.IsMap()) {
    throw ParamError(source + ": the top level must be a map of module sections");
  }
  const auto& known = known_modules();
  for (const auto& kv : root) {
    const std::string name = kv.first.as<std::string>();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      throw ParamError(source + ": unknown section '" + name + "'");
    }
  }
  const YAML::Node section = root[module];
  if (!section || section.IsNull()) {
    return;
  }
  if (!section.IsMap()) {
    throw ParamError(source + ": section '" + module + "' must be a map");
  }
  std::vector<std::pair<std::string, YAML::Node>> entries;
  flatten(section, "", entries);
  for (const auto& [key, value] : entries) {
    auto it = std::find_if(fields.begin(), fields.end(), [&](const Field& f) { return f.key == key; });
    if (it == fields.end()) {
      throw ParamError(source + ": unknown key '" + module + "." + key + "'");
    }
    if (!value.IsScalar()) {
      throw ParamError(source + ": " + module + "." + key + ": expected " + type_name(*it) + ", got a list or null");
    }
    set_from_string(*it, value.Scalar(), source + ": " + module + ".");
  }
}

// The value's kind as --help shows it (CLI11 would print TEXT for every flag: they are read as
// text and converted strictly by set_from_string()).
std::string help_type_name(const Field& field) {
  return std::visit(
      [](auto* p) -> std::string {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, bool>) return "BOOL";
        if constexpr (std::is_same_v<T, int>) return "INT";
        if constexpr (std::is_same_v<T, int64_t>) return "INT64";
        if constexpr (std::is_same_v<T, double>) return "FLOAT";
        if constexpr (std::is_same_v<T, std::string>) return "TEXT";
      },
      field.value);
}

}  // namespace

void set_from_string(const Field& field, const std::string& text, const std::string& context) {
  const bool ok = std::visit(
      [&](auto* p) -> bool {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, bool>) {
          if (text == "true" || text == "1") {
            *p = true;
            return true;
          }
          if (text == "false" || text == "0") {
            *p = false;
            return true;
          }
          return false;
        } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, int64_t>) {
          return parse_integer(text, *p);
        } else if constexpr (std::is_same_v<T, double>) {
          return parse_double(text, *p);
        } else {
          *p = text;
          return true;
        }
      },
      field.value);
  if (!ok) {
    throw ParamError(context + field.key + ": expected " + type_name(field) + ", got '" + text + "'");
  }
}

std::string to_string(const Field& field) {
  return std::visit(
      [](auto* p) -> std::string {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, bool>) {
          return *p ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::string>) {
          return *p;
        } else if constexpr (std::is_same_v<T, double>) {
          // The shortest text that parses back to the same value ("20", "0.02", "1e-04").
          char buf[64];
          auto [end, ec] = std::to_chars(buf, buf + sizeof buf, *p);
          return ec == std::errc() ? std::string(buf, end) : std::string("nan");
        } else {
          return std::to_string(*p);
        }
      },
      field.value);
}

const std::vector<std::string>& known_modules() {
  static const std::vector<std::string> modules = {"slam",  "planning", "exploration", "motion", "firmware",
                                                   "sim",   "lidar",    "serial",      "vision", "eval", "rplidar", "viewer"};
  return modules;
}

void apply_yaml_text(const std::string& text, const std::string& module, const std::vector<Field>& fields,
                     const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParamError(source_name + ": not valid YAML: " + e.what());
  }
  apply_node(root, module, fields, source_name);
}

void apply_yaml_file(const std::string& path, const std::string& module, const std::vector<Field>& fields) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ParamError(path + ": cannot read config file");
  } catch (const YAML::Exception& e) {
    throw ParamError(path + ": not valid YAML: " + e.what());
  }
  apply_node(root, module, fields, path);
}

std::string dump_yaml(const std::string& module, const std::vector<Field>& fields) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << module << YAML::Value;
  // Rebuild the nesting from the dotted keys (fields of one section are contiguous).
  YAML::Node section(YAML::NodeType::Map);
  for (const auto& f : fields) {
    YAML::Node node = section;
    std::string rest = f.key;
    for (size_t dot; (dot = rest.find('.')) != std::string::npos; rest = rest.substr(dot + 1)) {
      node.reset(node[rest.substr(0, dot)]);
    }
    node[rest] = to_string(f);
  }
  out << section << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

Binder::Binder(cli::App& app) : app_(app.cli11()) {
  app_.add_option("--config", config_path_, "YAML parameter file (see config/botlab.yaml)")->check(CLI::ExistingFile);
  app_.add_flag("--dump-config", dump_, "Print the effective parameters as YAML and exit");
}

void Binder::add_module(const std::string& module, std::vector<Field> fields, const std::string& flag_prefix) {
  for (const auto& f : fields) {
    const std::string flag = "--" + flag_prefix + f.key;
    const std::string slot = module + "\n" + f.key;
    app_.add_option_function<std::string>(
            flag, [this, slot](const std::string& v) { flag_values_[slot] = v; },
            f.help + " [default " + to_string(f) + "]")
        ->type_name(help_type_name(f))
        ->group(module + " parameters");
  }
  modules_.push_back(Module{module, std::move(fields), flag_prefix});
}

bool Binder::apply() {
  for (const auto& m : modules_) {
    if (!config_path_.empty()) {
      apply_yaml_file(config_path_, m.name, m.fields);
    }
    for (const auto& f : m.fields) {
      auto it = flag_values_.find(m.name + "\n" + f.key);
      if (it != flag_values_.end()) {
        set_from_string(f, it->second, "--" + m.flag_prefix);
      }
    }
  }
  if (dump_) {
    for (const auto& m : modules_) {
      std::cout << dump_yaml(m.name, m.fields);
    }
    return false;
  }
  return true;
}

}  // namespace botlab::params
