// The `dataset:` section: which scenes `hernav collect` walks through and where the frames go.
#pragma once
#include <string>
#include <vector>

#include "hernav/core/config_schema.hpp"

namespace hernav::ae {

// Procedural rooms made for the dataset (thesis §4.1: 4 categories x 20 training scenes and x 10
// held-out scenes, here the test rooms); written under <dataset>/scenes/.
struct GeneratedScenesConfig {
  int train_per_category = 0;
  int test_per_category = 0;
  int seed = 1;
  std::vector<std::string> categories{"kitchen", "living_room", "bedroom", "bathroom"};

  template <class V>
  void visit(V& v) {
    v.field("train_per_category", train_per_category, "generated training rooms per category", config::Range{0, 10000});
    v.renamed("val_per_category", "test_per_category");  // before the test rooms were named so
    v.field("test_per_category", test_per_category, "generated test rooms per category (never trained on)",
            config::Range{0, 10000});
    v.field("seed", seed, "generator seed (the test rooms are the rooms after the training ones)",
            config::Range{0, 2147483647});
    v.field("categories", categories, "room categories to generate");
  }
};

struct DatasetConfig {
  config::Path path;  // empty: <run_dir>/dataset
  int frames_per_scene = 160;
  std::vector<config::Path> train_scenes;
  std::vector<config::Path> test_scenes;
  bool include_sim_scenes = true;  // the navigation scenes join the training split
  bool overwrite = false;
  GeneratedScenesConfig generated;

  template <class V>
  void visit(V& v) {
    v.field("path", path, "dataset folder; empty: <run_dir>/dataset (several runs may share one)");
    v.field("frames_per_scene", frames_per_scene, "frames from random-policy rollouts per scene (thesis: 160)",
            config::Range{1, 10000000});
    v.field("train_scenes", train_scenes, "scene.yaml files of the training split");
    v.renamed("val_scenes", "test_scenes");
    v.field("test_scenes", test_scenes, "scene.yaml files of the test split (rooms never trained on)");
    v.field("include_sim_scenes", include_sim_scenes, "add sim.scenes to the training split");
    v.field("overwrite", overwrite, "replace an existing dataset (otherwise collect refuses)");
    v.section("generated", generated);
  }
};

}  // namespace hernav::ae
