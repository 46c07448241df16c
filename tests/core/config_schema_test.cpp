// The typed config: defaults, overrides, and one precise line for each kind of mistake.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hernav/core/config_schema.hpp"

namespace hernav {
namespace {

struct Inner {
  double size = 0.5;
  std::string mode = "fast";
  template <class V>
  void visit(V& v) {
    v.field("size", size, "a size", config::Range{0.0, 1.0});
    v.field("mode", mode, "a mode", config::OneOf{"fast", "slow"});
  }
};

struct Outer {
  int count = 3;
  bool flag = false;
  config::Path file;
  Inner inner;
  template <class V>
  void visit(V& v) {
    v.field("count", count, "a count", config::Range{1, 10});
    v.field("flag", flag, "a flag");
    v.field("file", file, "a file");
    v.section("inner", inner);
  }
};

class ConfigSchema : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / ("hernav_cfg_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto path = dir / "test.yaml";
    std::ofstream(path) << text;
    return path;
  }
  std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
    const auto path = write(text);
    try {
      Outer o;
      config::Document::load(path, sets).read_into(o);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(ConfigSchema, DefaultsStayWhenKeysAreMissing) {
  Outer o;
  config::Document::load(write("count: 7\n"), {}).read_into(o);
  EXPECT_EQ(o.count, 7);
  EXPECT_FALSE(o.flag);
  EXPECT_DOUBLE_EQ(o.inner.size, 0.5);
  EXPECT_EQ(o.inner.mode, "fast");
}

TEST_F(ConfigSchema, SetOverridesFileAndCreatesSections) {
  Outer o;
  config::Document::load(write("count: 7\n"), {"count=9", "inner.size=0.25", "inner.mode=slow"}).read_into(o);
  EXPECT_EQ(o.count, 9);
  EXPECT_DOUBLE_EQ(o.inner.size, 0.25);
  EXPECT_EQ(o.inner.mode, "slow");
}

TEST_F(ConfigSchema, RelativePathsResolveAgainstTheConfigFolder) {
  const auto path = write("file: data/x.bin\n");
  Outer o;
  config::Document::load(path, {}).read_into(o);
  EXPECT_EQ(o.file.path(), (std::filesystem::absolute(path).parent_path() / "data/x.bin").lexically_normal());
}

TEST_F(ConfigSchema, UnknownKeyNamesFileLineAndSuggests) {
  const std::string e = error_of("count: 2\ninner:\n  sise: 0.3\n");
  EXPECT_NE(e.find("test.yaml:3: inner.sise: unknown key (did you mean 'size'?)"), std::string::npos) << e;
}

TEST_F(ConfigSchema, WrongTypeSaysWhatWasExpected) {
  const std::string e = error_of("count: many\n");
  EXPECT_NE(e.find("test.yaml:1: count: expected an integer, got 'many'"), std::string::npos) << e;
  const std::string f = error_of("inner: 3\n");
  EXPECT_NE(f.find("test.yaml:1: inner: expected a section"), std::string::npos) << f;
}

TEST_F(ConfigSchema, OutOfRangeGivesTheRange) {
  const std::string e = error_of("flag: true\ninner:\n  size: 4.5\n");
  EXPECT_NE(e.find("test.yaml:3: inner.size: expected a value in [0, 1], got 4.5"), std::string::npos) << e;
  const std::string f = error_of("inner: {mode: medium}\n");
  EXPECT_NE(f.find("inner.mode: expected one of {fast, slow}, got 'medium'"), std::string::npos) << f;
}

TEST_F(ConfigSchema, SetErrorsPointAtTheCommandLine) {
  const std::string e = error_of("count: 2\n", {"inner.size=2"});
  EXPECT_NE(e.find("--set inner.size: expected a value in [0, 1], got 2"), std::string::npos) << e;
  const std::string f = error_of("count: 2\n", {"cout=2"});
  EXPECT_NE(f.find("--set cout: unknown key (did you mean 'count'?)"), std::string::npos) << f;
  const std::string g = error_of("count: 2\n", {"count"});
  EXPECT_NE(g.find("expected key.path=value"), std::string::npos) << g;
}

TEST_F(ConfigSchema, BrokenYamlAndMissingFileAreErrors) {
  EXPECT_NE(error_of("count: [1, 2\n").find("not valid YAML"), std::string::npos);
  try {
    Outer o;
    config::Document::load("/nonexistent/x.yaml", {}).read_into(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.yaml: config file not found"), std::string::npos);
  }
}

TEST_F(ConfigSchema, WrittenYamlReadsBackToTheSameValues) {
  Outer o;
  o.count = 5;
  o.flag = true;
  o.inner.size = 0.1 + 0.2;  // not representable in short decimal
  o.inner.mode = "slow";
  const std::string yaml = config::to_yaml(o);
  Outer back;
  config::Document::load(write(yaml), {}).read_into(back);
  EXPECT_EQ(back.count, 5);
  EXPECT_TRUE(back.flag);
  EXPECT_EQ(back.inner.size, o.inner.size);
  EXPECT_EQ(back.inner.mode, "slow");
}

TEST(EditDistance, CountsEdits) {
  EXPECT_EQ(config::edit_distance("grid_size", "grid_size"), 0u);
  EXPECT_EQ(config::edit_distance("gird_size", "grid_size"), 2u);
  EXPECT_EQ(config::edit_distance("", "abc"), 3u);
}

}  // namespace
}  // namespace hernav
