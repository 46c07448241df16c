#include "hernav/core/json_writer.hpp"

#include <cmath>
#include <cstdio>

namespace hernav {

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (static_cast<unsigned char>(ch) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", ch);
      out += buffer;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

namespace {

template <class T>
JsonArray array_of(const std::vector<T>& values) {
  JsonArray a;
  for (const auto& v : values) a.add(v);
  return a;
}

}  // namespace

JsonObject& JsonObject::add(std::string_view key, double value) { return add_raw(key, json_number(value)); }

JsonObject& JsonObject::add(std::string_view key, std::optional<double> value) {
  return add_raw(key, value ? json_number(*value) : "null");
}

JsonObject& JsonObject::add(std::string_view key, std::string_view text) { return add_raw(key, json_string(text)); }

JsonObject& JsonObject::add(std::string_view key, const std::vector<int>& values) {
  return add(key, array_of(values));
}

JsonObject& JsonObject::add(std::string_view key, const std::vector<double>& values) {
  return add(key, array_of(values));
}

JsonObject& JsonObject::add(std::string_view key, const std::vector<std::string>& values) {
  return add(key, array_of(values));
}

JsonObject& JsonObject::add(std::string_view key, const JsonObject& object) { return add_raw(key, object.str()); }

JsonObject& JsonObject::add(std::string_view key, const JsonArray& array) { return add_raw(key, array.str()); }

JsonObject& JsonObject::add_raw(std::string_view key, std::string_view json) {
  if (count_ > 0) body_ += break_.empty() ? layout_.separator : break_;
  break_.clear();
  body_ += json_string(key);
  body_ += ": ";
  body_ += json;
  ++count_;
  return *this;
}

JsonObject& JsonObject::add_null(std::string_view key) { return add_raw(key, "null"); }

JsonObject& JsonObject::break_line(std::string_view indent) {
  break_ = ",\n";
  break_ += indent;
  return *this;
}

std::string JsonObject::str() const { return "{" + layout_.open + body_ + layout_.close + "}"; }

JsonArray& JsonArray::add(double value) { return add_raw(json_number(value)); }

JsonArray& JsonArray::add(std::optional<double> value) { return add_raw(value ? json_number(*value) : "null"); }

JsonArray& JsonArray::add(std::string_view text) { return add_raw(json_string(text)); }

JsonArray& JsonArray::add(const JsonObject& object) { return add_raw(object.str()); }

JsonArray& JsonArray::add(const JsonArray& array) { return add_raw(array.str()); }

JsonArray& JsonArray::add_raw(std::string_view json) {
  if (count_ > 0) body_ += layout_.separator;
  body_ += json;
  ++count_;
  return *this;
}

std::string JsonArray::str() const { return "[" + layout_.open + body_ + layout_.close + "]"; }

}  // namespace hernav
