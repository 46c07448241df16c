// An experiment file (`hernav experiment experiments/table-a4/config.yaml`): a base preset, the two sets of
// task rules, and a list of configurations, each a name and the config keys it changes. Every
// configuration runs under each of its rules for each seed; docs/experiments.md describes the file.
#pragma once
#include <string>
#include <vector>

#include "hernav/core/config_schema.hpp"

namespace hernav::exp {

// The keys that make a run follow the thesis's rules or hernav's variant (--set syntax).
struct RulesConfig {
  std::vector<std::string> thesis;
  std::vector<std::string> hernav;

  template <class V>
  void visit(V& v) {
    v.field("thesis", thesis, "keys of the thesis's rules (collision ends the episode, the thesis's HER)");
    v.field("hernav", hernav, "keys of hernav's variant (the collision incentive removed, the best HER strategy)");
  }
};

// configs[].group: the report section a configuration appears in.
enum class ReportGroup { table, her_ablation, generalisation };
constexpr auto enum_names(ReportGroup) {
  return config::names<ReportGroup>({{ReportGroup::table, "table"},
                                     {ReportGroup::her_ablation, "her-ablation"},
                                     {ReportGroup::generalisation, "generalisation"}});
}

// configs[].train_scenes: config: sim.scenes; dataset: the dataset's training split; generated:
// the first train_rooms of the experiment's generated training rooms (generated_rooms).
enum class TrainScenes { config, dataset, generated };
constexpr auto enum_names(TrainScenes) {
  return config::names<TrainScenes>(
      {{TrainScenes::config, "config"}, {TrainScenes::dataset, "dataset"}, {TrainScenes::generated, "generated"}});
}

// generated_rooms: the rooms agents with `train_scenes: generated` train on, made by the room
// generator under <run_dir>/shared/rooms/ once, for the largest train_rooms asked for. Room i
// (0-based) is of category i mod 4, so the first N rooms of any count are the same rooms and
// each category has a quarter of them.
struct GeneratedRoomsConfig {
  int seed = 2;  // not the dataset's generator seed: these rooms are neither the autoencoder's nor the test rooms
  std::vector<std::string> categories{"kitchen", "living_room", "bedroom", "bathroom"};

  template <class V>
  void visit(V& v) {
    v.field("seed", seed, "generator seed of the agents' training rooms (must differ from dataset.generated.seed)",
            config::Range{0, 2147483647});
    v.field("categories", categories, "room categories, taken in turn");
  }
};

// room_sets: generated rooms no agent trains on, each set from a generator seed of its own
// (neither the autoencoder's dataset.generated.seed nor generated_rooms.seed), with its
// evaluation episodes drawn once into shared/episodes-<set>-rooms.json, which every run plays.
// The test set is sealed: an experiment evaluates it only when asked with --open-test-set.
struct RoomSetConfig {
  int seed = 0;
  int rooms = 0;  // 0: no such set

  template <class V>
  void visit(V& v) {
    v.field("seed", seed, "generator seed of the set's rooms (its own: no other set's, not the autoencoder's)",
            config::Range{0, 2147483647});
    v.field("rooms", rooms, "rooms in the set (0: none), the categories in turn", config::Range{0, 40000});
  }
};

// How the evaluation episodes of every room set (and of the hand-made rooms) are drawn
// (task/episode_draw.hpp); the task rules are the base preset's.
struct EpisodeSetConfig {
  int per_room = 5;
  std::vector<double> bin_edges_m{1.0, 2.0, 3.0};
  int seed = 1;

  template <class V>
  void visit(V& v) {
    v.field("per_room", per_room, "evaluation episodes per room", config::Range{1, 100000});
    v.field("bin_edges_m", bin_edges_m, "geodesic distance bins' edges in metres; the first is the minimum");
    v.field("seed", seed, "seed of the draw", config::Range{0, 2147483647});
  }
};

struct RoomSetsConfig {
  RoomSetConfig validation{3, 0};
  RoomSetConfig test{4, 0};
  std::vector<config::Path> hand_made;  // rooms written by hand for the sealed test (set hand-made-rooms)
  // Rooms written by hand that choices may be made on (set development-rooms): a test set's rooms
  // once it has been opened, so that the next lever is judged on them and a new set is sealed.
  std::vector<config::Path> development;
  EpisodeSetConfig episodes;

  template <class V>
  void visit(V& v) {
    v.section("validation", validation);
    v.section("test", test);
    v.field("hand_made", hand_made,
            "scene.yaml files of rooms written by hand for the test: set hand-made-rooms, sealed as test-rooms is");
    v.field("development", development,
            "scene.yaml files of rooms written by hand for choices (an opened test's rooms): set development-rooms, not "
            "sealed");
    v.section("episodes", episodes);
  }
};

struct ExperimentEntry {
  std::string name;
  ReportGroup group = ReportGroup::table;  // table | her-ablation | generalisation: the report section
  std::string row;                 // the thesis's row label, shown in the table
  std::string description;
  std::vector<std::string> rules{"thesis", "hernav"};
  int seeds = 0;                   // 0: the experiment's seeds
  std::vector<std::string> set;    // config keys of this configuration (--set syntax)
  TrainScenes train_scenes = TrainScenes::config;  // config | dataset | generated (see TrainScenes)
  int train_rooms = 0;             // rooms of generated_rooms (train_scenes: generated)
  std::string curve;               // entries with the same curve form one line of the scaling plot
  // validation: held-out goals in the rooms it trained on (task.goal_split); train: its training
  // goals there; test: the dataset's test rooms, never seen by the agent or the autoencoder;
  // bundled: the four hand-made rooms of scenes/, which the generator never made. From episodes
  // files: validation-rooms and test-rooms (room_sets), bundled-rooms (the four hand-made rooms of
  // scenes/, development rooms), development-rooms (room_sets.development), hand-made-rooms
  // (room_sets.hand_made, sealed).
  std::vector<std::string> evaluate{"validation", "train"};
  double thesis_success = -1;      // the thesis's validation success, -1 when it has none
  double target = -1;              // hernav's target for the first evaluation, -1 when none

  template <class V>
  void visit(V& v) {
    v.field("name", name, "configuration name (a folder name: letters, digits, '-', '_')");
    v.field("group", group, "report section");
    v.field("row", row, "row label of the thesis's table (may be empty)");
    v.field("description", description, "one line for the report");
    v.field("rules", rules, "rules to run it under: thesis, hernav or both");
    v.field("seeds", seeds, "seeds (0: the experiment's seeds)", config::Range{0, 1000});
    v.field("set", set, "config keys of this configuration, as with --set");
    v.field("train_scenes", train_scenes,
            "config (sim.scenes), dataset (the dataset's training scenes) or generated (train_rooms of generated_rooms)");
    v.field("train_rooms", train_rooms, "generated training rooms (train_scenes: generated)", config::Range{0, 40000});
    v.field("curve", curve, "name of the scaling plot's line this entry is a point of (x: train_rooms)");
    v.field("evaluate", evaluate,
            "evaluation sets, the first is the headline: validation, train, test, bundled, validation-rooms, "
            "test-rooms (sealed), bundled-rooms, development-rooms, hand-made-rooms (sealed)");
    v.field("thesis_success", thesis_success, "the thesis's validation success in [0, 1] (-1: none)",
            config::Range{-1.0, 1.0});
    v.field("target", target, "hernav's target for the first evaluation in [0, 1] (-1: none)", config::Range{-1.0, 1.0});
  }
};

struct ExperimentConfig {
  config::Path base;               // the preset every run starts from
  std::string run_dir = "runs/experiment";  // relative to the current folder
  int seeds = 3;                   // seeds 1 .. seeds
  std::vector<std::string> shared; // keys for every run and for the shared dataset and autoencoder
  RulesConfig rules;
  GeneratedRoomsConfig generated_rooms;
  RoomSetsConfig room_sets;
  std::vector<ExperimentEntry> configs;
  std::string notes;               // a paragraph for the top of the report (the budget, the preset)
  std::string digest;              // CRC-32 of the file, its base preset and the overrides (not a key)

  template <class V>
  void visit(V& v) {
    v.field("base", base, "the preset every run starts from (relative to this file)");
    v.field("notes", notes, "a paragraph for the top of report.md");
    v.field("run_dir", run_dir, "experiment folder (relative to the current folder)");
    v.field("seeds", seeds, "seeds per configuration (1 .. seeds)", config::Range{1, 1000});
    v.field("shared", shared, "config keys for every run, the dataset and the autoencoder (--set syntax)");
    v.section("rules", rules);
    v.section("generated_rooms", generated_rooms);
    v.section("room_sets", room_sets);
    v.list("configs", configs, "the configurations to run");
  }
};

// The evaluation sets played from an episodes file, and whether a set is sealed (the test rooms,
// generated or hand-made).
bool episodes_file_set(const std::string& set);
bool sealed_set(const std::string& set);
// The name a set has in the final record (results.json): test, hand-made, else the set's own.
std::string claim_set_name(const std::string& set);

// Reads and checks an experiment file: names unique and usable as folders, rules known,
// evaluation sets known. Errors name the file and key.
ExperimentConfig load_experiment(const std::filesystem::path& file, const std::vector<std::string>& overrides);

}  // namespace hernav::exp
