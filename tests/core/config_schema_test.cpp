// The typed config: defaults, overrides, and one precise line for each kind of mistake.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hernav/core/config_schema.hpp"

namespace hernav {
namespace {

// A named option; the word of very_slow differs from the enumerator's name on purpose.
enum class Mode { fast, slow, very_slow };
constexpr auto enum_names(Mode) {
  return config::names<Mode>({{Mode::fast, "fast"}, {Mode::slow, "slow"}, {Mode::very_slow, "very-slow"}});
}

struct Inner {
  double size = 0.5;
  Mode mode = Mode::fast;
  template <class V>
  void visit(V& v) {
    v.field("size", size, "a size", config::Range{0.0, 1.0});
    v.field("mode", mode, "a mode");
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
  EXPECT_EQ(o.inner.mode, Mode::fast);
}

TEST_F(ConfigSchema, SetOverridesFileAndCreatesSections) {
  Outer o;
  config::Document::load(write("count: 7\n"), {"count=9", "inner.size=0.25", "inner.mode=slow"}).read_into(o);
  EXPECT_EQ(o.count, 9);
  EXPECT_DOUBLE_EQ(o.inner.size, 0.25);
  EXPECT_EQ(o.inner.mode, Mode::slow);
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

// Found by fuzzing (tests/fuzz): a list or a section used as a key, here from a stray comma in a
// flow map, once escaped as yaml-cpp's "bad conversion" (an internal error, not one clear line).
TEST_F(ConfigSchema, AKeyThatIsNoNameIsOneClearError) {
  const std::string e = error_of("inner: {size :,[0.3, 1]}\n");
  EXPECT_NE(e.find("test.yaml:1: inner: "), std::string::npos) << e;
  EXPECT_NE(e.find("expected a key name, got a list as a key"), std::string::npos) << e;
  EXPECT_NE(error_of("{a: 1}: 2\n").find("expected a key name, got a section as a key"), std::string::npos);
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
  EXPECT_NE(f.find("inner.mode: expected one of {fast, slow, very-slow}, got 'medium'"), std::string::npos) << f;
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
  o.inner.mode = Mode::slow;
  const std::string yaml = config::to_yaml(o);
  Outer back;
  config::Document::load(write(yaml), {}).read_into(back);
  EXPECT_EQ(back.count, 5);
  EXPECT_TRUE(back.flag);
  EXPECT_EQ(back.inner.size, o.inner.size);
  EXPECT_EQ(back.inner.mode, Mode::slow);
}

// Lists of whole numbers (layer widths) are written as integers and still read back exactly.
struct Widths {
  std::vector<double> widths{8, 16, 0.25};
  template <class V>
  void visit(V& v) {
    v.field("widths", widths, "filters", config::Range{0, 4096});
  }
};

TEST_F(ConfigSchema, WholeNumbersInListsAreWrittenAsIntegers) {
  const Widths w;
  const std::string yaml = config::to_yaml(w);
  EXPECT_NE(yaml.find("widths: [8, 16, 0.25]"), std::string::npos) << yaml;
  Widths back;
  back.widths.clear();
  config::Document::load(write(yaml), {}).read_into(back);
  EXPECT_EQ(back.widths, w.widths);
}

// A config text written by an older Writer ("8.0") matches the same values; a real change is
// named by its key, with both values.
TEST(FirstDifference, ComparesNumbersByValueAndNamesTheKey) {
  EXPECT_EQ(config::first_difference("a: [8.0, 16.0]\nb: {c: 1.0, d: x}\n", "a: [8, 16]\nb: {c: 1, d: x}\n"), "");
  EXPECT_EQ(config::first_difference("a: [8, 16]\n", "a: [8, 32]\n"), "a[1]: 16, 32");
  EXPECT_EQ(config::first_difference("b: {c: 1, d: x}\n", "b: {c: 1, d: y}\n"), "b.d: x, y");
  EXPECT_EQ(config::first_difference("a: [8, 16]\n", "a: [8]\n"), "a: 2 items, 1");
  EXPECT_EQ(config::first_difference("a: 1\n", "a: 1\nz: 2\n"), "z: only in the second");
}

TEST_F(ConfigSchema, NamedOptionReadsEachWordToItsValue) {
  for (const auto& [word, mode] : {std::pair{"fast", Mode::fast}, std::pair{"slow", Mode::slow},
                                   std::pair{"very-slow", Mode::very_slow}}) {
    Outer o;
    o.inner.mode = Mode::slow == mode ? Mode::fast : Mode::slow;  // not the value the file names
    config::Document::load(write(std::string("inner:\n  mode: ") + word + "\n"), {}).read_into(o);
    EXPECT_EQ(o.inner.mode, mode) << word;
    Outer set;
    config::Document::load(write("count: 2\n"), {std::string("inner.mode=") + word}).read_into(set);
    EXPECT_EQ(set.inner.mode, mode) << word;
  }
}

TEST_F(ConfigSchema, NamedOptionRejectsOtherWordsLikeBefore) {
  const auto path = write("count: 2\ninner:\n  mode: very_slow\n");
  std::string e;
  try {
    Outer o;
    config::Document::load(path, {}).read_into(o);
  } catch (const Error& error) {
    e = error.what();
  }
  // The enumerator's own name is not a word of the option: only the table's words are.
  EXPECT_EQ(e, path.string() + ":3: inner.mode: expected one of {fast, slow, very-slow}, got 'very_slow'");
  EXPECT_EQ(error_of("count: 2\n", {"inner.mode=Fast"}),
            "--set inner.mode: expected one of {fast, slow, very-slow}, got 'Fast'");
  const std::string list = error_of("inner:\n  mode: [fast]\n");
  EXPECT_NE(list.find("test.yaml:2: inner.mode: expected a string, got a list"), std::string::npos) << list;
  const std::string map = error_of("inner: {mode: {fast: 1}}\n");
  EXPECT_NE(map.find("test.yaml:1: inner.mode: expected a string, got a section"), std::string::npos) << map;
}

TEST_F(ConfigSchema, NamedOptionIsWrittenAsItsWord) {
  Outer o;
  o.inner.mode = Mode::very_slow;
  const std::string yaml = config::to_yaml(o);
  EXPECT_NE(yaml.find("mode: very-slow"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("very_slow"), std::string::npos) << yaml;
  o.inner.mode = Mode::fast;
  EXPECT_NE(config::to_yaml(o).find("mode: fast"), std::string::npos);
}

TEST_F(ConfigSchema, NamedOptionRoundTripsYamlToStructToYaml) {
  const std::string text = "count: 4\ninner:\n  size: 0.25\n  mode: very-slow\n";
  Outer o;
  config::Document::load(write(text), {}).read_into(o);
  ASSERT_EQ(o.inner.mode, Mode::very_slow);
  const std::string yaml = config::to_yaml(o);
  Outer back;
  config::Document::load(write(yaml), {}).read_into(back);
  EXPECT_EQ(back.inner.mode, Mode::very_slow);
  EXPECT_EQ(config::to_yaml(back), yaml);
}

TEST(NamedOption, NamesAndWordsComeFromTheTable) {
  EXPECT_STREQ(config::name_of(Mode::fast), "fast");
  EXPECT_STREQ(config::name_of(Mode::very_slow), "very-slow");
  static_assert(config::from_name<Mode>("slow") == Mode::slow);
  EXPECT_EQ(config::from_name<Mode>("very-slow"), Mode::very_slow);
  EXPECT_EQ(config::from_name<Mode>("very_slow"), std::nullopt);
  EXPECT_EQ(config::from_name<Mode>(""), std::nullopt);
  EXPECT_EQ(config::words_of<Mode>(), "fast, slow, very-slow");
  EXPECT_THROW(config::name_of(static_cast<Mode>(7)), Error);
}

TEST(EditDistance, CountsEdits) {
  EXPECT_EQ(config::edit_distance("grid_size", "grid_size"), 0u);
  EXPECT_EQ(config::edit_distance("gird_size", "grid_size"), 2u);
  EXPECT_EQ(config::edit_distance("", "abc"), 3u);
}

}  // namespace
}  // namespace hernav
