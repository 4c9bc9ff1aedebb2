#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include "common/cli.hpp"
#include <filesystem>
#include <fstream>

#include "common/params.hpp"

using namespace botlab::params;

namespace {
struct Inner {
  double k1 = 0.02;
  int stride = 1;
  template <class V>
  void visit(V& v) {
    v("k1", k1, "rotational noise");
    v("stride", stride, "ray stride");
  }
};
struct Outer {
  bool enabled = true;
  std::string name = "maze";
  int64_t seed = 7;
  Inner action;
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("name", name);
    v("seed", seed);
    v.section("action", action);
  }
};

std::string temp_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("botlab_params_" + name + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}
}  // namespace

TEST(Params, FlattensNestedSections) {
  Outer p;
  const auto f = fields_of(p);
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f[3].key, "action.k1");
  EXPECT_EQ(to_string(f[3]), "0.02");
}

TEST(Params, YamlOverridesDefaults) {
  Outer p;
  apply_yaml_text("slam:\n  enabled: false\n  action:\n    k1: 0.5\n  seed: 99\n", "slam", fields_of(p));
  EXPECT_FALSE(p.enabled);
  EXPECT_DOUBLE_EQ(p.action.k1, 0.5);
  EXPECT_EQ(p.action.stride, 1);  // untouched
  EXPECT_EQ(p.seed, 99);
}

TEST(Params, OtherModulesSectionsAreLeftAlone) {
  Outer p;
  apply_yaml_text("motion:\n  anything: 1\n", "slam", fields_of(p));
  EXPECT_TRUE(p.enabled);
}

TEST(Params, UnknownKeyIsAnErrorNamingTheKey) {
  Outer p;
  try {
    apply_yaml_text("slam:\n  action:\n    k3: 1\n", "slam", fields_of(p));
    FAIL() << "no error";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("slam.action.k3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(apply_yaml_text("slma:\n  seed: 1\n", "slam", fields_of(p)), ParamError);
}

TEST(Params, WrongTypeIsAnErrorNamingTheKey) {
  Outer p;
  try {
    apply_yaml_text("slam:\n  action:\n    stride: 2.5\n", "slam", fields_of(p));
    FAIL() << "no error";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("action.stride"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("integer"), std::string::npos) << e.what();
  }
  EXPECT_THROW(apply_yaml_text("slam:\n  enabled: yes please\n", "slam", fields_of(p)), ParamError);
  EXPECT_THROW(apply_yaml_text("slam:\n  action:\n    k1: .nan\n", "slam", fields_of(p)), ParamError);
  EXPECT_THROW(apply_yaml_text("slam:\n  action: [1, 2]\n", "slam", fields_of(p)), ParamError);
  EXPECT_THROW(apply_yaml_text("slam: [\n", "slam", fields_of(p)), ParamError);
}

TEST(Params, FlagsOverrideTheConfigFile) {
  const auto path = temp_file("flags", "slam:\n  seed: 5\n  action:\n    k1: 0.3\n");
  Outer p;
  botlab::cli::App app{"params test"};
  Binder binder(app);
  binder.bind("slam", p);
  const char* argv[] = {"prog", "--config", path.c_str(), "--action.k1", "0.4"};
  ASSERT_FALSE(app.parse(5, argv));
  EXPECT_TRUE(binder.apply());
  EXPECT_EQ(p.seed, 5);                // from the file
  EXPECT_DOUBLE_EQ(p.action.k1, 0.4);  // the flag wins
}

TEST(Params, BadFlagValueIsAnError) {
  Outer p;
  botlab::cli::App app{"params test"};
  Binder binder(app);
  binder.bind("slam", p);
  const char* argv[] = {"prog", "--seed", "many"};
  ASSERT_FALSE(app.parse(3, argv));
  try {
    binder.apply();
    FAIL() << "no error";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos);
  }
}

TEST(Params, HelpShowsEachFlagsType) {
  Outer p;
  botlab::cli::App app{"params test"};
  Binder binder(app);
  binder.bind("slam", p);
  const auto type_of = [&](const std::string& flag) { return app.cli11().get_option(flag)->get_type_name(); };
  EXPECT_EQ(type_of("--enabled"), "BOOL");
  EXPECT_EQ(type_of("--name"), "TEXT");
  EXPECT_EQ(type_of("--seed"), "INT64");
  EXPECT_EQ(type_of("--action.k1"), "FLOAT");
  EXPECT_EQ(type_of("--action.stride"), "INT");
  EXPECT_NE(app.cli11().help().find("--action.k1 FLOAT"), std::string::npos) << app.cli11().help();
}

TEST(Params, DumpIsLoadableAndEqualToTheDefaults) {
  Outer p;
  p.action.k1 = 0.125;
  p.name = "true";
  const std::string yaml = dump_yaml("slam", fields_of(p));
  Outer q;
  apply_yaml_text(yaml, "slam", fields_of(q));
  EXPECT_DOUBLE_EQ(q.action.k1, 0.125);
  EXPECT_EQ(q.name, "true");
}

TEST(Params, MissingConfigFileIsAnError) {
  Outer p;
  EXPECT_THROW(apply_yaml_file("/nonexistent/botlab.yaml", "slam", fields_of(p)), ParamError);
}

TEST(Params, NumbersPrintInTheirShortestExactForm) {
  double a = 20.0, b = 0.02, c = 1e-4, d = 0.1 + 0.2;
  int64_t big = int64_t{1} << 40;
  EXPECT_EQ(to_string(Field{"a", &a, ""}), "20");
  EXPECT_EQ(to_string(Field{"b", &b, ""}), "0.02");
  EXPECT_EQ(std::stod(to_string(Field{"c", &c, ""})), 1e-4);
  EXPECT_EQ(std::stod(to_string(Field{"d", &d, ""})), d);  // round-trips exactly
  EXPECT_EQ(to_string(Field{"big", &big, ""}), "1099511627776");
}
