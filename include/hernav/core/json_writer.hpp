// The JSON text hernav writes (eval.json, ae_summary.json, result.json, results.json, the
// benchmarks' --json): numbers as printf's "%.6g" (null when not finite, which JSON cannot hold),
// strings quoted and escaped, objects and arrays written member by member in the order added.
//
//   JsonObject o;
//   o.add("episodes", 3).add("success_rate", 0.95).add("name", "x").add_null("ratio");
//   o.str()  // {"episodes": 3, "success_rate": 0.95, "name": "x", "ratio": null}
#pragma once
#include <concepts>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hernav {

// One number ("%.6g"; null when NaN or infinite) and one quoted string (", \ and control
// characters escaped; other bytes, UTF-8 included, as they are).
std::string json_number(double v);
std::string json_string(std::string_view s);

// Where an object's or array's text breaks: after its opening bracket, between members, before its
// closing bracket (open and close are written even when it is empty). The default is one line:
// {"a": 1, "b": 2}; {.open = "\n  ", .separator = ",\n  ", .close = "\n"} puts a member per line.
struct JsonLayout {
  std::string open;
  std::string separator = ", ";
  std::string close;
};

class JsonArray;

// An integer's text; a bool as true/false.
template <std::integral T>
std::string json_integral(T value) {
  if constexpr (std::same_as<T, bool>) return value ? "true" : "false";
  else return std::to_string(value);
}

// An object: "key": value members in the order added. Every add returns the object, so calls chain.
class JsonObject {
 public:
  JsonObject() = default;
  explicit JsonObject(JsonLayout layout) : layout_(std::move(layout)) {}

  JsonObject& add(std::string_view key, double value);                 // null when not finite
  JsonObject& add(std::string_view key, std::optional<double> value);  // null when empty or not finite
  template <std::integral T>
  JsonObject& add(std::string_view key, T value) {  // bool as true/false
    return add_raw(key, json_integral(value));
  }
  JsonObject& add(std::string_view key, std::string_view text);  // a string
  JsonObject& add(std::string_view key, const char* text) { return add(key, std::string_view(text)); }
  JsonObject& add(std::string_view key, const std::string& text) { return add(key, std::string_view(text)); }
  JsonObject& add(std::string_view key, const std::vector<int>& values);  // [1, 2, 3]
  JsonObject& add(std::string_view key, const std::vector<double>& values);
  JsonObject& add(std::string_view key, const std::vector<std::string>& values);
  JsonObject& add(std::string_view key, const JsonObject& object);
  JsonObject& add(std::string_view key, const JsonArray& array);
  // `json` as it is: text that is already JSON (another writer's output).
  JsonObject& add_raw(std::string_view key, std::string_view json);
  JsonObject& add_null(std::string_view key);
  // The next member starts a new line, after `indent`, instead of following the layout's separator.
  JsonObject& break_line(std::string_view indent);

  bool empty() const { return count_ == 0; }
  std::string str() const;

 private:
  JsonLayout layout_;
  std::string body_;
  std::string break_;  // the separator before the next member when break_line asked for one
  int count_ = 0;
};

// An array: values in the order added.
class JsonArray {
 public:
  JsonArray() = default;
  explicit JsonArray(JsonLayout layout) : layout_(std::move(layout)) {}

  JsonArray& add(double value);  // null when not finite
  JsonArray& add(std::optional<double> value);
  template <std::integral T>
  JsonArray& add(T value) {  // bool as true/false
    return add_raw(json_integral(value));
  }
  JsonArray& add(std::string_view text);
  JsonArray& add(const char* text) { return add(std::string_view(text)); }
  JsonArray& add(const std::string& text) { return add(std::string_view(text)); }
  JsonArray& add(const JsonObject& object);
  JsonArray& add(const JsonArray& array);
  JsonArray& add_raw(std::string_view json);
  JsonArray& add_null() { return add_raw("null"); }

  bool empty() const { return count_ == 0; }
  std::string str() const;

 private:
  JsonLayout layout_;
  std::string body_;
  int count_ = 0;
};

}  // namespace hernav
