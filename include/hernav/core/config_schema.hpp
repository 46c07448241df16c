// The typed-config machinery. Every config struct lists its keys once, in a visit() method:
//
//   template <class V> void visit(V& v) {
//     v.field("grid_size", grid_size, "grid cell size in metres", config::Range{0.01, 5.0});
//     v.section("camera", camera);
//   }
//
// and the same list then drives reading YAML (with file:line errors, unknown-key suggestions and
// range checks), writing the resolved config, and nothing else has to repeat the key names.
//
// A named option (one of a few words) is an enum whose words are listed once, next to the enum,
// in an enum_names() function that argument-dependent lookup finds:
//
//   enum class LossKind { mse, huber };
//   constexpr auto enum_names(LossKind) {
//     return config::names<LossKind>({{LossKind::mse, "mse"}, {LossKind::huber, "huber"}});
//   }
//
// A field of that type reads the word (any other fails with "expected one of {mse, huber}, got
// 'x'"), writes the word, and config::name_of(kind) turns it back into the word.
#pragma once
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "hernav/core/error.hpp"

namespace hernav::config {

// Inclusive numeric range a value must lie in.
struct Range {
  double lo;
  double hi;
};

// One word of a named option.
template <class E>
struct Named {
  E value;
  const char* word;
};

// The table an enum_names() function returns: names<E>({{E::a, "a"}, {E::b, "b"}}).
template <class E, std::size_t N>
constexpr std::array<Named<E>, N> names(const Named<E> (&list)[N]) {
  std::array<Named<E>, N> table{};
  for (std::size_t i = 0; i < N; ++i) table[i] = list[i];
  return table;
}

// An enum with an enum_names() table: a config field of this type is a named option.
template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  { enum_names(e) };
};

// The word of an option value ("huber" for LossKind::huber).
template <NamedEnum E>
constexpr const char* name_of(E value) {
  for (const auto& n : enum_names(E{}))
    if (n.value == value) return n.word;
  fail("config: enum value ", static_cast<long long>(value), " has no name");
}

// The value a word names, or nothing when it names none.
template <NamedEnum E>
constexpr std::optional<E> from_name(std::string_view word) {
  for (const auto& n : enum_names(E{}))
    if (word == n.word) return n.value;
  return std::nullopt;
}

// The words of an option in table order: {"mse", "huber"} (a command line's choices).
template <NamedEnum E>
std::vector<std::string> word_list() {
  std::vector<std::string> words;
  for (const auto& n : enum_names(E{})) words.emplace_back(n.word);
  return words;
}

// The same, comma-separated: "mse, huber".
template <NamedEnum E>
std::string words_of() {
  std::string list;
  for (const std::string& word : word_list<E>()) list += (list.empty() ? "" : ", ") + word;
  return list;
}

// A list of numbers must have exactly this many entries.
struct Size {
  std::size_t n;
};

// A path in a config file. Reading resolves it against the folder of the file that names it
// (or the current directory, for --set), so `value` is absolute once loaded.
struct Path {
  std::string value;
  std::filesystem::path path() const { return value; }
  bool empty() const { return value.empty(); }
};

// Where a value came from, for error messages: "file.yaml:12" or "--set a.b=c".
struct Origin {
  std::string file;
  std::set<std::string> set_paths;  // keys given on the command line with --set
  std::filesystem::path base_dir;   // relative Paths in the file resolve against this
};

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

// Scalar conversions; each throws config errors through the reader that calls it.
bool parse_scalar(const YAML::Node& node, bool& out);
bool parse_scalar(const YAML::Node& node, int& out);
bool parse_scalar(const YAML::Node& node, double& out);
bool parse_scalar(const YAML::Node& node, std::string& out);
const char* type_name(const bool&);
const char* type_name(const int&);
const char* type_name(const double&);
const char* type_name(const std::string&);

class Reader {
 public:
  Reader(const YAML::Node& node, const Origin& origin, std::string prefix);

  template <class T, class... Checks>
  void field(const char* key, T& value, const char* /*help*/, const Checks&... checks) {
    seen_.insert(key);
    YAML::Node child = node_[key];
    if (!child.IsDefined() || child.IsNull()) return;  // keep the default
    read_value(child, key, value);
    (check(child, key, value, checks), ...);
  }

  template <class S>
  void section(const char* key, S& sub) {
    seen_.insert(key);
    YAML::Node child = node_[key];
    if (!child.IsDefined() || child.IsNull()) return;
    if (!child.IsMap()) error(child, key, "expected a section (a map of keys), got ", describe(child));
    Reader nested(child, origin_, join(key));
    sub.visit(nested);
    nested.finish();
  }

  // A list of sections, each read into a fresh S (an empty list is allowed).
  template <class S>
  void list(const char* key, std::vector<S>& items, const char* /*help*/) {
    seen_.insert(key);
    YAML::Node child = node_[key];
    if (!child.IsDefined() || child.IsNull()) return;
    if (!child.IsSequence()) error(child, key, "expected a list of sections, got ", describe(child));
    items.clear();
    for (std::size_t i = 0; i < child.size(); ++i) {
      const std::string item_key = cat(key, "[", i, "]");
      if (!child[i].IsMap()) error(child[i], item_key, "expected a section (a map of keys), got ", describe(child[i]));
      S item;
      Reader nested(child[i], origin_, join(item_key));
      item.visit(nested);
      nested.finish();
      items.push_back(std::move(item));
    }
  }

  // A key's earlier name: a file that still uses it (an older run's config.resolved.yaml) reads as
  // if it gave the new one. Call it before the field() of the new name.
  void renamed(const char* old_key, const char* key) {
    renamed_.insert(old_key);
    YAML::Node old_node = node_[old_key];
    if (!old_node.IsDefined()) return;
    if (node_[key].IsDefined()) error(old_node, old_key, "is the earlier name of '", key, "': give one of them");
    node_[key] = old_node;
  }

  // Reports the first key in this map that no field() or section() asked for.
  void finish() const;

 private:
  std::string join(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  std::string where(const YAML::Node& node, const std::string& key) const;
  static std::string describe(const YAML::Node& node);
  template <class... Parts>
  [[noreturn]] void error(const YAML::Node& node, const std::string& key, Parts&&... parts) const {
    fail(where(node, key), ": ", std::forward<Parts>(parts)...);
  }

  template <class T>
  void read_value(const YAML::Node& node, const std::string& key, T& value) const {
    if (!node.IsScalar() || !parse_scalar(node, value))
      error(node, key, "expected ", type_name(value), ", got ", describe(node));
  }
  // A named option: one of its words.
  template <NamedEnum E>
  void read_value(const YAML::Node& node, const std::string& key, E& value) const {
    if (!node.IsScalar()) error(node, key, "expected a string, got ", describe(node));
    const std::optional<E> named = from_name<E>(node.Scalar());
    if (!named) error(node, key, "expected one of {", words_of<E>(), "}, got '", node.Scalar(), "'");
    value = *named;
  }
  void read_value(const YAML::Node& node, const std::string& key, Path& value) const;
  void read_value(const YAML::Node& node, const std::string& key, std::vector<Path>& value) const;
  void read_value(const YAML::Node& node, const std::string& key, std::vector<std::string>& value) const;
  void read_value(const YAML::Node& node, const std::string& key, std::vector<double>& value) const;

  template <class T>
  void check(const YAML::Node& node, const std::string& key, const T& value, const Range& range) const {
    if constexpr (std::is_arithmetic_v<T>) {
      if (!(static_cast<double>(value) >= range.lo && static_cast<double>(value) <= range.hi))
        error(node, key, "expected a value in [", range.lo, ", ", range.hi, "], got ", value);
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      for (const double x : value)
        if (!(x >= range.lo && x <= range.hi))
          error(node, key, "expected values in [", range.lo, ", ", range.hi, "], got ", x);
    }
  }
  // A list of numbers: `Size{n}` fixes its length.
  void check(const YAML::Node& node, const std::string& key, const std::vector<double>& value, const Size& size) const;

  YAML::Node node_;
  const Origin& origin_;
  std::string prefix_;
  std::set<std::string> seen_;
  std::set<std::string> renamed_;  // earlier names, accepted but never suggested
};

// Writes the struct as commented YAML (the `config show` output and config.resolved.yaml).
class Writer {
 public:
  explicit Writer(YAML::Emitter& out) : out_(out) {}

  template <class T, class... Checks>
  void field(const char* key, const T& value, const char* help, const Checks&...) {
    out_ << YAML::Key << key << YAML::Value;
    write_value(value);
    if (help && *help) out_ << YAML::Comment(help);
  }
  template <class S>
  void section(const char* key, S& sub) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    sub.visit(*this);
    out_ << YAML::EndMap;
  }
  template <class S>
  void list(const char* key, std::vector<S>& items, const char* help) {
    out_ << YAML::Key << key << YAML::Value;
    if (help && *help) out_ << YAML::Comment(help);
    out_ << YAML::BeginSeq;
    for (auto& item : items) {
      out_ << YAML::BeginMap;
      item.visit(*this);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }
  void renamed(const char*, const char*) {}  // only the current name is written

 private:
  template <class T>
  void write_value(const T& value) { out_ << value; }
  template <NamedEnum E>
  void write_value(const E& value) { out_ << std::string(name_of(value)); }
  void write_value(const double& value);
  void write_value(const Path& value) { out_ << value.value; }
  void write_value(const std::vector<Path>& value);
  void write_value(const std::vector<std::string>& value);
  void write_value(const std::vector<double>& value);

  YAML::Emitter& out_;
};

// A YAML file with command-line overrides applied, ready to be read into any config struct.
class Document {
 public:
  // Loads `file` (an empty path means no file: every key keeps its default) and applies each
  // "a.b.c=value" override in turn.
  static Document load(const std::filesystem::path& file, const std::vector<std::string>& overrides);

  template <class S>
  void read_into(S& config) const {
    Reader reader(root_, origin_, "");
    config.visit(reader);
    reader.finish();
  }

  const Origin& origin() const { return origin_; }

  // A key that moved to another section ("sim.max_steps" to "task.max_steps"): a file or --set
  // that still gives the old path reads as if it gave the new one (an Error when both are given).
  void move_key(const std::string& from, const std::string& to);

 private:
  void apply_override(const std::string& assignment);
  YAML::Node root_;
  Origin origin_;
};

// Where two YAML texts (to_yaml's) first differ, as "key.sub: a, b" with both values; empty when
// they agree. Numbers are compared by value, so "8" and "8.0" agree: a text written by an older
// Writer still matches the same config.
std::string first_difference(const std::string& a, const std::string& b);

// Reads a text written by to_yaml (as a checkpoint keeps its architecture) into a config struct,
// checked as a config file would be. Keys the text lacks keep their defaults, so a text written
// before a key existed reads as that key's default. `source` names the text in errors.
template <class S>
S from_yaml(const std::string& text, const std::string& source) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(source, ": not valid YAML: ", e.what());
  }
  if (!node.IsMap()) fail(source, ": expected a map of config keys");
  const Origin origin{source, {}, std::filesystem::current_path()};
  S config;
  Reader reader(node, origin, "");
  config.visit(reader);
  reader.finish();
  return config;
}

template <class S>
std::string to_yaml(const S& config) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  Writer writer(out);
  // visit() is shared with the Reader, so it is not const; the Writer only reads.
  const_cast<S&>(config).visit(writer);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace hernav::config
