#include "hernav/core/config_schema.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>

#include "hernav/core/files.hpp"
#include "hernav/core/python_package.hpp"

namespace hernav::config {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

bool parse_scalar(const YAML::Node& node, bool& out) {
  const std::string& s = node.Scalar();
  if (s == "true" || s == "True" || s == "yes" || s == "on") return out = true, true;
  if (s == "false" || s == "False" || s == "no" || s == "off") return out = false, true;
  return false;
}

bool parse_scalar(const YAML::Node& node, int& out) {
  const std::string& s = node.Scalar();
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max())
    return false;
  out = static_cast<int>(v);
  return true;
}

bool parse_scalar(const YAML::Node& node, double& out) {
  const std::string& s = node.Scalar();
  if (s.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v)) return false;
  out = v;
  return true;
}

bool parse_scalar(const YAML::Node& node, std::string& out) {
  out = node.Scalar();
  return true;
}

const char* type_name(const bool&) { return "true or false"; }
const char* type_name(const int&) { return "an integer"; }
const char* type_name(const double&) { return "a number"; }
const char* type_name(const std::string&) { return "a string"; }

Reader::Reader(const YAML::Node& node, const Origin& origin, std::string prefix)
    : node_(node), origin_(origin), prefix_(std::move(prefix)) {}

std::string Reader::where(const YAML::Node& node, const std::string& key) const {
  // No key: the section itself.
  const std::string path = !key.empty() ? join(key) : prefix_.empty() ? "top level" : prefix_;
  // A key given with --set (or inside a section given with --set) has no line in any file.
  for (const auto& set_path : origin_.set_paths)
    if (path == set_path || path.rfind(set_path + ".", 0) == 0) return "--set " + path;
  if (origin_.file.empty()) return path;
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return origin_.file + ": " + path;
  return cat(origin_.file, ":", mark.line + 1, ": ", path);
}

std::string Reader::describe(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a section";
  return "nothing";
}

void Reader::finish() const {
  for (const auto& item : node_) {
    // A key that is a list or a section (`[1, 2]: 3`, or a stray comma in a flow map) is no name.
    if (!item.first.IsScalar()) error(item.first, "", "expected a key name, got ", describe(item.first), " as a key");
    const std::string key = item.first.Scalar();
    if (seen_.count(key) || renamed_.count(key)) continue;
    std::string best;
    std::size_t best_distance = std::numeric_limits<std::size_t>::max();
    for (const auto& known : seen_) {
      const std::size_t d = edit_distance(key, known);
      if (d < best_distance) best_distance = d, best = known;
    }
    std::string hint;
    if (!best.empty() && best_distance <= std::max<std::size_t>(2, key.size() / 3))
      hint = " (did you mean '" + best + "'?)";
    else if (!seen_.empty()) {
      hint = " (known keys:";
      for (const auto& known : seen_) hint += " " + known;
      hint += ")";
    }
    error(item.first, key, "unknown key", hint);
  }
}

void Reader::read_value(const YAML::Node& node, const std::string& key, Path& value) const {
  std::string text;
  if (!node.IsScalar() || !parse_scalar(node, text)) error(node, key, "expected a path, got ", describe(node));
  if (text.empty()) {
    value.value.clear();
    return;
  }
  // package:NAME/PATH names a file of an installed Python package (core/python_package.hpp).
  if (is_package_path(text)) {
    try {
      value.value = resolve_package_path(text).string();
    } catch (const Error& e) {
      error(node, key, e.what());
    }
    return;
  }
  std::filesystem::path p(text);
  const bool from_command_line = where(node, key).rfind("--set", 0) == 0;
  if (p.is_relative()) p = (from_command_line ? std::filesystem::current_path() : origin_.base_dir) / p;
  value.value = p.lexically_normal().string();
}

void Reader::read_value(const YAML::Node& node, const std::string& key, std::vector<Path>& value) const {
  if (!node.IsSequence()) error(node, key, "expected a list of paths, got ", describe(node));
  value.clear();
  for (std::size_t i = 0; i < node.size(); ++i) {
    Path p;
    read_value(node[i], cat(key, "[", i, "]"), p);
    value.push_back(p);
  }
}

void Reader::read_value(const YAML::Node& node, const std::string& key, std::vector<std::string>& value) const {
  if (!node.IsSequence()) error(node, key, "expected a list of strings, got ", describe(node));
  value.clear();
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (!node[i].IsScalar()) error(node[i], cat(key, "[", i, "]"), "expected a string, got ", describe(node[i]));
    value.push_back(node[i].Scalar());
  }
}

void Reader::read_value(const YAML::Node& node, const std::string& key, std::vector<double>& value) const {
  if (!node.IsSequence()) error(node, key, "expected a list of numbers, got ", describe(node));
  value.clear();
  for (std::size_t i = 0; i < node.size(); ++i) {
    double x = 0;
    if (!node[i].IsScalar() || !parse_scalar(node[i], x))
      error(node[i], cat(key, "[", i, "]"), "expected a number, got ", describe(node[i]));
    value.push_back(x);
  }
}

void Reader::check(const YAML::Node& node, const std::string& key, const std::vector<double>& value,
                   const Size& size) const {
  if (value.size() != size.n) error(node, key, "expected a list of ", size.n, " numbers, got ", value.size());
}

void Writer::write_value(const double& value) {
  // Shortest text that reads back as the same double.
  char buffer[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  std::string text(buffer);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  out_ << text;
}

void Writer::write_value(const std::vector<Path>& value) {
  out_ << YAML::Flow << YAML::BeginSeq;
  for (const auto& p : value) out_ << p.value;
  out_ << YAML::EndSeq;
}

void Writer::write_value(const std::vector<double>& value) {
  out_ << YAML::Flow << YAML::BeginSeq;
  for (const double x : value) {
    // Whole numbers as such: these lists are mostly widths and strides ([8, 16, 32], not 8.0).
    if (std::abs(x) < 1e15 && x == std::trunc(x))
      out_ << static_cast<long long>(x);
    else
      write_value(x);
  }
  out_ << YAML::EndSeq;
}

void Writer::write_value(const std::vector<std::string>& value) {
  out_ << YAML::Flow << YAML::BeginSeq;
  for (const auto& s : value) out_ << s;
  out_ << YAML::EndSeq;
}

Document Document::load(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  Document doc;
  if (!file.empty()) {
    doc.origin_.file = file.string();
    std::string why;
    if (!is_file(file, &why)) fail(file.string(), ": config file not found", why.empty() ? "" : " (" + why + ")");
    try {
      doc.root_ = YAML::LoadFile(file.string());
    } catch (const YAML::ParserException& e) {
      fail(file.string(), ":", e.mark.line + 1, ": not valid YAML: ", e.msg);
    } catch (const YAML::Exception& e) {
      fail(file.string(), ": cannot read: ", e.what());
    }
    doc.origin_.base_dir = std::filesystem::absolute(file).parent_path();
  } else {
    doc.origin_.base_dir = std::filesystem::current_path();
  }
  if (!doc.root_.IsDefined() || doc.root_.IsNull()) doc.root_ = YAML::Node(YAML::NodeType::Map);
  if (!doc.root_.IsMap()) fail(file.string(), ": expected a map of config keys at the top level");
  for (const auto& assignment : overrides) doc.apply_override(assignment);
  return doc;
}

void Document::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) fail("--set ", assignment, ": expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    fail("--set ", assignment, ": value is not valid YAML: ", e.msg);
  }
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (parts.back().empty()) fail("--set ", assignment, ": empty key in '", path, "'");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node current;
  current.reset(root_);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = current[parts[i]];
    if (!next.IsDefined() || next.IsNull()) {
      current[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(current[parts[i]]);
    } else if (!next.IsMap()) {
      fail("--set ", assignment, ": '", parts[i], "' is a value, not a section");
    }
    current.reset(next);
  }
  current[parts.back()] = value;
  origin_.set_paths.insert(path);
}

namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

// The map holding the last part of `parts`, or an undefined node when a section on the way is
// missing; with `make`, missing sections are made.
YAML::Node parent_of(YAML::Node root, const std::vector<std::string>& parts, bool make) {
  YAML::Node current;
  current.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = current[parts[i]];
    if (!next.IsDefined() || next.IsNull()) {
      if (!make) return YAML::Node(YAML::NodeType::Undefined);
      current[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(current[parts[i]]);
    }
    if (!next.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    current.reset(next);
  }
  return current;
}

}  // namespace

void Document::move_key(const std::string& from, const std::string& to) {
  const std::vector<std::string> old_parts = split_path(from), new_parts = split_path(to);
  YAML::Node old_parent = parent_of(root_, old_parts, false);
  if (!old_parent.IsDefined() || !old_parent.IsMap() || !old_parent[old_parts.back()].IsDefined()) return;
  const YAML::Node value = old_parent[old_parts.back()];
  YAML::Node new_parent = parent_of(root_, new_parts, true);
  if (!new_parent.IsDefined()) fail(from, " moved to ", to, ", but a key on the way there is a value");
  if (new_parent[new_parts.back()].IsDefined())
    fail(from, " is the earlier place of ", to, ": give one of them (", to, ")");
  new_parent[new_parts.back()] = value;
  old_parent.remove(old_parts.back());
  // Errors about a value given with --set keep saying --set, under the key's new path.
  std::set<std::string> renamed;
  for (const auto& set_path : origin_.set_paths)
    if (set_path == from || set_path.rfind(from + ".", 0) == 0)
      renamed.insert(to + set_path.substr(from.size()));
    else
      renamed.insert(set_path);
  origin_.set_paths = std::move(renamed);
}

namespace {

std::string scalar_text(const YAML::Node& n) { return n.IsScalar() ? n.Scalar() : n.IsNull() ? "null" : "(a block)"; }

std::string difference(const YAML::Node& a, const YAML::Node& b, const std::string& key) {
  const auto differ = [&] { return key + ": " + scalar_text(a) + ", " + scalar_text(b); };
  if (a.Type() != b.Type()) return differ();
  if (a.IsScalar()) {
    if (a.Scalar() == b.Scalar()) return "";
    double x = 0, y = 0;
    const bool numbers = YAML::convert<double>::decode(a, x) && YAML::convert<double>::decode(b, y);
    return numbers && x == y ? "" : differ();
  }
  if (a.IsSequence()) {
    if (a.size() != b.size()) return key + ": " + std::to_string(a.size()) + " items, " + std::to_string(b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      if (auto d = difference(a[i], b[i], key + "[" + std::to_string(i) + "]"); !d.empty()) return d;
    return "";
  }
  if (a.IsMap()) {
    const std::string prefix = key.empty() ? "" : key + ".";
    for (const auto& kv : a) {
      const std::string name = kv.first.as<std::string>();
      if (!b[name]) return prefix + name + ": only in the first";
      if (auto d = difference(kv.second, b[name], prefix + name); !d.empty()) return d;
    }
    for (const auto& kv : b)
      if (!a[kv.first.as<std::string>()]) return prefix + kv.first.as<std::string>() + ": only in the second";
  }
  return "";
}

}  // namespace

std::string first_difference(const std::string& a, const std::string& b) {
  return difference(YAML::Load(a), YAML::Load(b), "");
}

}  // namespace hernav::config
