#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hernav/core/json_writer.hpp"

namespace hernav {
namespace {

TEST(JsonNumber, SixSignificantDigitsAndNullWhenNotFinite) {
  EXPECT_EQ(json_number(0), "0");
  EXPECT_EQ(json_number(0.95), "0.95");
  EXPECT_EQ(json_number(1.0 / 3.0), "0.333333");
  EXPECT_EQ(json_number(-2.5), "-2.5");
  EXPECT_EQ(json_number(1234567.0), "1.23457e+06");
  EXPECT_EQ(json_number(1e-7), "1e-07");
  EXPECT_EQ(json_number(NAN), "null");
  EXPECT_EQ(json_number(INFINITY), "null");
  EXPECT_EQ(json_number(-INFINITY), "null");
}

TEST(JsonString, QuotesAndEscapes) {
  EXPECT_EQ(json_string(""), "\"\"");
  EXPECT_EQ(json_string("plain"), "\"plain\"");
  EXPECT_EQ(json_string("say \"hi\""), "\"say \\\"hi\\\"\"");
  EXPECT_EQ(json_string("a\\b"), "\"a\\\\b\"");
  EXPECT_EQ(json_string("line\nnext\ttab"), "\"line\\u000anext\\u0009tab\"");
  EXPECT_EQ(json_string(std::string("\x01\x1f", 2)), "\"\\u0001\\u001f\"");
  EXPECT_EQ(json_string("café ±"), "\"café ±\"");  // UTF-8 passes through
}

TEST(JsonObject, MembersInOrderOnOneLine) {
  JsonObject o;
  o.add("episodes", 3).add("success_rate", 0.95).add("name", "x").add_null("ratio");
  EXPECT_EQ(o.str(), "{\"episodes\": 3, \"success_rate\": 0.95, \"name\": \"x\", \"ratio\": null}");
}

TEST(JsonObject, EmptyObject) {
  EXPECT_EQ(JsonObject().str(), "{}");
  EXPECT_TRUE(JsonObject().empty());
  EXPECT_FALSE(JsonObject().add("a", 1).empty());
}

TEST(JsonObject, NumbersAsJsonNumberDoes) {
  const double values[] = {0.1, 1.0 / 3.0, 1234567.0, -0.0001234, 42.0, NAN, INFINITY};
  for (const double v : values) EXPECT_EQ(JsonObject().add("v", v).str(), "{\"v\": " + json_number(v) + "}");
  EXPECT_EQ(JsonObject().add("v", NAN).add("w", -INFINITY).str(), "{\"v\": null, \"w\": null}");
  EXPECT_EQ(JsonObject().add("v", 2.5f).str(), "{\"v\": 2.5}");  // a float is a double
}

TEST(JsonObject, Integers) {
  EXPECT_EQ(JsonObject()
                .add("int", -7)
                .add("int64", std::int64_t{40000000000})
                .add("size", std::size_t{12})
                .add("max", std::numeric_limits<std::int64_t>::max())
                .str(),
            "{\"int\": -7, \"int64\": 40000000000, \"size\": 12, \"max\": 9223372036854775807}");
}

TEST(JsonObject, Booleans) {
  EXPECT_EQ(JsonObject().add("yes", true).add("no", false).str(), "{\"yes\": true, \"no\": false}");
}

TEST(JsonObject, OptionalNumbers) {
  const std::optional<double> none, some = 1.5, nan = NAN;
  EXPECT_EQ(JsonObject().add("a", none).add("b", some).add("c", nan).str(), "{\"a\": null, \"b\": 1.5, \"c\": null}");
}

TEST(JsonObject, StringsAndKeysAreEscaped) {
  const std::string text = "a \"b\"\n";
  EXPECT_EQ(JsonObject().add("k\"ey", text).add("view", std::string_view("v")).str(),
            "{\"k\\\"ey\": \"a \\\"b\\\"\\u000a\", \"view\": \"v\"}");
}

TEST(JsonObject, Vectors) {
  EXPECT_EQ(JsonObject()
                .add("counts", std::vector<int>{3, 0, 12})
                .add("none", std::vector<int>{})
                .add("values", std::vector<double>{0.5, NAN, 1.0 / 3.0})
                .add("names", std::vector<std::string>{"a", "b\\"})
                .str(),
            "{\"counts\": [3, 0, 12], \"none\": [], \"values\": [0.5, null, 0.333333], \"names\": [\"a\", \"b\\\\\"]}");
}

TEST(JsonObject, Nesting) {
  JsonObject inner;
  inner.add("spl", 0.5).add("f1", 0.25);
  JsonArray list;
  list.add(1).add(JsonObject().add("x", 2)).add(JsonArray().add("y"));
  EXPECT_EQ(JsonObject().add("train", inner).add("list", list).add("empty", JsonObject()).str(),
            "{\"train\": {\"spl\": 0.5, \"f1\": 0.25}, \"list\": [1, {\"x\": 2}, [\"y\"]], \"empty\": {}}");
}

TEST(JsonObject, RawTextAsItIs) {
  const std::string evals = JsonObject().add("success_rate", 1).str();
  EXPECT_EQ(JsonObject().add_raw("evals", evals).add_raw("n", "null").str(),
            "{\"evals\": {\"success_rate\": 1}, \"n\": null}");
}

TEST(JsonObject, LayoutOneMemberPerLine) {
  JsonObject o({.open = "\n  ", .separator = ",\n  ", .close = "\n"});
  o.add("a", 1).add("b", "two");
  EXPECT_EQ(o.str(), "{\n  \"a\": 1,\n  \"b\": \"two\"\n}");
  EXPECT_EQ(JsonObject({.open = "\n  ", .separator = ",\n  ", .close = "\n"}).str(), "{\n  \n}");
}

TEST(JsonObject, BreakLineStartsTheNextMemberOnANewLine) {
  JsonObject o;
  o.add("a", 1).add("b", 2).break_line("     ").add("c", 3).add("d", 4).break_line("  ").add("e", 5);
  EXPECT_EQ(o.str(), "{\"a\": 1, \"b\": 2,\n     \"c\": 3, \"d\": 4,\n  \"e\": 5}");
}

TEST(JsonArray, Values) {
  EXPECT_EQ(JsonArray().str(), "[]");
  EXPECT_TRUE(JsonArray().empty());
  JsonArray a;
  a.add(1).add(0.5).add(NAN).add(std::optional<double>{}).add("s").add(true).add_null().add_raw("{}");
  EXPECT_EQ(a.str(), "[1, 0.5, null, null, \"s\", true, null, {}]");
}

TEST(JsonArray, LayoutIsWrittenEvenWhenEmpty) {
  JsonArray runs({.open = "\n      ", .separator = ",\n      ", .close = ""});
  EXPECT_EQ(runs.str(), "[\n      ]");
  runs.add(JsonObject().add("seed", 1)).add(JsonObject().add("seed", 2));
  EXPECT_EQ(runs.str(), "[\n      {\"seed\": 1},\n      {\"seed\": 2}]");
}

}  // namespace
}  // namespace hernav
