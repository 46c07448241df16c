#include "hernav/exp/experiment_config.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/scenegen/scene_generator.hpp"

namespace hernav::exp {
namespace {

bool usable_as_folder(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (const char ch : name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_')) return false;
  return true;
}

}  // namespace

bool episodes_file_set(const std::string& set) {
  return set == "validation-rooms" || set == "test-rooms" || set == "bundled-rooms" || set == "development-rooms" ||
         set == "hand-made-rooms";
}
bool sealed_set(const std::string& set) { return set == "test-rooms" || set == "hand-made-rooms"; }

std::string claim_set_name(const std::string& set) {
  if (set == "test-rooms") return "test";
  if (set == "hand-made-rooms") return "hand-made";
  return set;
}

ExperimentConfig load_experiment(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const auto document = config::Document::load(file, overrides);
  ExperimentConfig e;
  document.read_into(e);
  const std::string where = file.string();
  if (e.base.empty()) fail(where, ": base: name the preset every run starts from (e.g. base: default.yaml)");
  if (!std::filesystem::is_regular_file(e.base.path())) fail(where, ": base: ", e.base.value, ": file not found");
  if (e.configs.empty()) fail(where, ": configs: the experiment lists no configuration");
  std::set<std::string> names;
  for (std::size_t i = 0; i < e.configs.size(); ++i) {
    const ExperimentEntry& c = e.configs[i];
    const std::string key = cat(where, ": configs[", i, "]");
    if (!usable_as_folder(c.name))
      fail(key, ".name: '", c.name, "' must be 1-64 letters, digits, '-' or '_' (it names a folder)");
    if (!names.insert(c.name).second) fail(key, ".name: '", c.name, "' appears twice");
    if (c.rules.empty()) fail(key, ".rules: run it under at least one of thesis, hernav");
    for (const auto& r : c.rules)
      if (r != "thesis" && r != "hernav") fail(key, ".rules: '", r, "' is not one of thesis, hernav");
    if (c.evaluate.empty()) fail(key, ".evaluate: name at least one evaluation set (validation, train, test, bundled)");
    for (const auto& s : c.evaluate) {
      if (s == "held-out") fail(key, ".evaluate: 'held-out' is now called 'test' (rooms never seen)");
      if (s != "train" && s != "validation" && s != "test" && s != "bundled" && !episodes_file_set(s))
        fail(key, ".evaluate: '", s,
             "' is not one of validation, train, test, bundled, validation-rooms, test-rooms, bundled-rooms, "
             "development-rooms, hand-made-rooms");
      if (s == "hand-made-rooms" && e.room_sets.hand_made.empty())
        fail(key, ".evaluate: hand-made-rooms needs room_sets.hand_made (the rooms' scene.yaml files)");
      if (s == "development-rooms" && e.room_sets.development.empty())
        fail(key, ".evaluate: development-rooms needs room_sets.development (the rooms' scene.yaml files)");
      if ((s == "validation-rooms" && e.room_sets.validation.rooms < 1) || (s == "test-rooms" && e.room_sets.test.rooms < 1))
        fail(key, ".evaluate: ", s, " needs room_sets.", s.substr(0, s.find('-')), ".rooms");
    }
    const bool generated = c.train_scenes == TrainScenes::generated;
    if (generated && c.train_rooms < 1)
      fail(key, ".train_rooms: train_scenes: generated needs the number of rooms (train_rooms: 100)");
    if (!generated && c.train_rooms != 0)
      fail(key, ".train_rooms: only with train_scenes: generated (this entry trains on ", config::name_of(c.train_scenes),
           " scenes)");
    if (!c.curve.empty() && !generated) fail(key, ".curve: a scaling curve's points need train_scenes: generated");
  }
  const auto& categories = e.generated_rooms.categories;
  if (categories.empty()) fail(where, ": generated_rooms.categories: name at least one room category");
  for (const auto& category : categories)
    if (std::find(scenegen::generator_categories().begin(), scenegen::generator_categories().end(), category) ==
        scenegen::generator_categories().end())
      fail(where, ": generated_rooms.categories: unknown category '", category,
           "' (expected kitchen, living_room, bedroom or bathroom)");
  // Every set of rooms from a generator seed of its own: a shared seed would share rooms.
  const auto& r = e.room_sets;
  std::vector<std::pair<std::string, int>> seeds{{"generated_rooms.seed", e.generated_rooms.seed}};
  if (r.validation.rooms > 0) seeds.emplace_back("room_sets.validation.seed", r.validation.seed);
  if (r.test.rooms > 0) seeds.emplace_back("room_sets.test.seed", r.test.seed);
  for (std::size_t i = 0; i < seeds.size(); ++i)
    for (std::size_t j = i + 1; j < seeds.size(); ++j)
      if (seeds[i].second == seeds[j].second)
        fail(where, ": ", seeds[j].first, " is ", seeds[j].second, ", as ", seeds[i].first,
             " is: the two sets would share rooms; give each set its own seed");
  // Shards of one experiment must plan the same runs: the digest says whether two calls read the same.
  std::string text = read_file(file) + '\0' + read_file(e.base.path());
  for (const auto& o : overrides) text += '\0' + o;
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08x", crc32_of(text.data(), text.size()));
  e.digest = hex;
  return e;
}

}  // namespace hernav::exp
