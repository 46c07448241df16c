#include "hernav/ae/collect.hpp"

#include <algorithm>
#include <fstream>
#include <memory>

#include "hernav/ae/frame_dataset.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/prefetch.hpp"
#include "hernav/core/progress.hpp"
#include "hernav/core/rng.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/core/stop_request.hpp"
#include "hernav/scenegen/scene_generator.hpp"
#include "hernav/sim/render_device.hpp"
#include "hernav/sim/scene_world.hpp"
#include "hernav/task/nav_task.hpp"

namespace hernav::ae {
namespace {

// Generated rooms: the first train_per_category of each category train, the next test ones test.
void add_generated(const GeneratedScenesConfig& g, const std::filesystem::path& folder, std::vector<std::string>& train,
                   std::vector<std::string>& test) {
  const int per_category = g.train_per_category + g.test_per_category;
  if (per_category == 0) return;
  Progress progress("generate rooms", std::int64_t(g.categories.size()) * per_category);
  std::int64_t done = 0;
  const auto& known = scenegen::generator_categories();
  for (const auto& category : g.categories) {
    // One category per entry ("all" would make four times the rooms this split expects).
    if (std::find(known.begin(), known.end(), category) == known.end())
      fail("dataset.generated.categories: unknown category '", category, "' (expected kitchen, living_room, bedroom ",
           "or bathroom)");
    scenegen::GeneratorOptions options;
    options.category = category;
    options.count = per_category;
    options.seed = static_cast<std::uint64_t>(g.seed);
    options.out = folder;
    options.force = true;
    options.room_written = [&] { progress.update(++done); };
    const auto paths = scenegen::generate_scenes(options);
    for (int i = 0; i < per_category; ++i)
      (i < g.train_per_category ? train : test).push_back(paths[static_cast<std::size_t>(i)].string());
  }
  progress.finish();
}

// Random-policy episodes of the task in one scene (`world`, loaded from scene_path) until `frames`
// frames are taken; each step's view counts, and an episode that ends starts the next. Drawn on
// `device`, which every room's walker shares.
void roll_out(std::shared_ptr<const sim::SceneWorld> world, const std::string& scene_path, int scene_index, int frames,
              const sim::SimConfig& config, const task::TaskConfig& rules,
              const std::shared_ptr<sim::RenderDevice>& device, Rng& rng, FrameDataset& out, Progress& progress,
              std::int64_t& done) {
  sim::SimConfig one_room = config;
  one_room.scenes = {config::Path{scene_path}};
  task::NavTask walker(one_room, rules, {std::move(world)});
  walker.sim().use_render_device(device);
  const auto next_episode = [&] { walker.begin(walker.draw(rng, task::GoalSet::train)); };
  next_episode();
  // The walk first, then its frames drawn together (FrameSource::frames), a chunk at a time: the
  // actions never depend on the pixels.
  constexpr int kChunk = 256;
  std::vector<sim::AgentState> walk;
  std::vector<int> poses;
  for (int begin = 0; begin < frames; begin += kChunk) {
    walk.clear();
    poses.clear();
    for (int k = begin; k < std::min(frames, begin + kChunk); ++k) {
      walk.push_back(walker.state().agent);
      poses.push_back(walker.state().agent.pose);
      const auto result = walker.step(static_cast<int>(rng.below(static_cast<std::uint64_t>(walker.action_count()))));
      if (result.over()) next_episode();
    }
    const std::vector<sim::FrameView> views = walker.sim().frames(0).frames(poses);
    for (std::size_t k = 0; k < walk.size(); ++k) {
      const auto& o = walk[k];
      out.add(scene_index, o.pose, o.heading, o.position.cast<float>(), views[k].rgb);
      progress.update(++done);
    }
  }
}

void write_manifest(const std::filesystem::path& file, const FrameDataset& train, const FrameDataset& test) {
  std::string text = "index,split,scene,x,z,heading\n";
  const auto rows = [&](const FrameDataset& d, const char* split) {
    for (std::size_t i = 0; i < d.size(); ++i)
      text += cat(i, ",", split, ",", d.scenes[static_cast<std::size_t>(d.scene[i])], ",", d.position[i].x(), ",",
                  d.position[i].y(), ",", d.heading[i], "\n");
  };
  rows(train, "train");
  rows(test, "test");
  write_file_atomic(file, text);
}

}  // namespace

std::filesystem::path dataset_dir(const DatasetConfig& dataset, const std::filesystem::path& run_dir) {
  return dataset.path.empty() ? RunFiles(run_dir).dataset() : dataset.path.path();
}

CollectSummary collect(const DatasetConfig& dataset, const sim::SimConfig& sim, const task::TaskConfig& rules,
                       const std::filesystem::path& run_dir, std::uint64_t seed) {
  const std::filesystem::path dir = dataset_dir(dataset, run_dir);
  if (std::filesystem::exists(split_file(dir, "train")) && !dataset.overwrite)
    fail(dir.string(), ": a dataset is already there; set dataset.overwrite=true (or --force) to replace it");
  const std::filesystem::path staging = dir.string() + ".partial";
  std::filesystem::remove_all(staging);
  make_directories(staging);

  std::vector<std::string> train, test;
  if (dataset.include_sim_scenes)
    for (const auto& s : sim.scenes) train.push_back(s.value);
  for (const auto& s : dataset.train_scenes) train.push_back(s.value);
  for (const auto& s : dataset.test_scenes) test.push_back(s.value);
  // Generated rooms live in the dataset folder, so the dataset says what it was made from.
  add_generated(dataset.generated, staging / "scenes", train, test);
  if (train.empty()) fail("dataset: no training scenes (dataset.train_scenes, sim.scenes or dataset.generated)");
  if (test.empty()) fail("dataset: no test scenes (dataset.test_scenes or dataset.generated.test_per_category)");
  for (const auto& v : test)
    for (const auto& t : train)
      if (v == t) fail("dataset: ", v, " is in both the training and the test split");

  FrameDataset train_set, test_set;
  for (FrameDataset* d : {&train_set, &test_set}) d->width = sim.camera.width, d->height = sim.camera.height;
  const auto total = static_cast<std::int64_t>((train.size() + test.size()) * static_cast<std::size_t>(dataset.frames_per_scene));
  Progress progress("collect", total);
  std::int64_t done = 0;
  Rng rng(seed);
  sim::SimConfig walk_config = sim;
  walk_config.pose_cache = false;  // each frame is used once
  const auto device = std::make_shared<sim::RenderDevice>(walk_config);
  std::vector<std::string> rooms = train;
  rooms.insert(rooms.end(), test.begin(), test.end());
  // Rooms load (assimp, Bullet, the grid) two ahead while one is walked and drawn: loading one
  // at a time took two thirds of collect's time on one core and left the other idle.
  Prefetch<std::shared_ptr<const sim::SceneWorld>> loader(
      rooms.size(), 2, [&](std::size_t i) { return sim::load_scene_world(rooms[i], walk_config); });
  for (const auto& [names, set] : {std::pair{&train, &train_set}, std::pair{&test, &test_set}}) {
    for (std::size_t i = 0; i < names->size(); ++i) {
      if (stop_requested()) {
        std::filesystem::remove_all(staging);
        progress.finish();
        throw_stopped("collect: stopped before the dataset was complete; nothing was written (a dataset is collected in one go)");
      }
      // Paths inside the staging folder are recorded as they will be after the rename.
      std::string recorded = (*names)[i];
      if (recorded.rfind(staging.string(), 0) == 0) recorded = dir.string() + recorded.substr(staging.string().size());
      set->scenes.push_back(recorded);
      Rng scene_rng(rng.split());
      roll_out(loader.next(), (*names)[i], static_cast<int>(i), dataset.frames_per_scene, walk_config, rules, device,
               scene_rng, *set, progress, done);
    }
  }
  progress.finish();
  train_set.save(split_file(staging, "train"));
  test_set.save(split_file(staging, "test"));
  write_manifest(staging / "manifest.csv", train_set, test_set);

  std::filesystem::remove_all(dir);
  std::error_code ec;
  std::filesystem::rename(staging, dir, ec);
  if (ec) fail(dir.string(), ": cannot move the collected dataset into place: ", ec.message());
  return {dir, train_set.size(), test_set.size(), train.size(), test.size()};
}

}  // namespace hernav::ae
