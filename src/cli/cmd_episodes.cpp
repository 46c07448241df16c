// `hernav episodes [config.yaml] (--scene S ... | --scene-list F) --out FILE [--per-room N]
// [--bins E,E,...] [--seed S] [--goals G]`: evaluation episodes drawn once, as a file that
// `hernav eval --episodes-file` plays (task/episode_file.hpp).
#include <fstream>
#include <iostream>

#include "hernav/cli/cli.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/task/episode_draw.hpp"
#include "hernav/task/episode_file.hpp"

namespace hernav::cli {
namespace {

// The scene.yaml paths of a list file: one per line, blank lines and #-comments skipped, relative
// paths taken from the list's folder (what `hernav gen-scenes` prints, redirected into a file).
std::vector<std::filesystem::path> read_scene_list(const std::filesystem::path& list) {
  std::istringstream in(read_file(list));
  std::vector<std::filesystem::path> scenes;
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    const std::filesystem::path p(line);
    scenes.push_back(p.is_absolute() ? p : list.parent_path() / p);
  }
  if (scenes.empty()) fail(list.string(), ": no scene.yaml listed");
  return scenes;
}

}  // namespace

void add_episodes_command(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    std::vector<std::string> scenes;
    std::string scene_list, out, goals = "any";
    std::vector<double> bins{1.0, 2.0, 3.0};
    int per_room = 5;
    std::uint64_t seed = 1;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "episodes", "draw evaluation episodes once into a file, so every agent is measured on the same episodes");
  add_config_options(*command, options->config, /*with_run_dir=*/false);
  auto* scene = command->add_option("--scene", options->scenes, "a room's scene.yaml (repeatable)")->check(CLI::ExistingFile);
  command->add_option("--scene-list", options->scene_list, "a file of scene.yaml paths, one per line (gen-scenes' output)")
      ->check(CLI::ExistingFile)
      ->excludes(scene);
  command->add_option("--out", options->out, "the episodes file to write (JSON)")->required();
  command->add_option("--per-room", options->per_room, "episodes per room")->check(CLI::Range(1, 100000))->capture_default_str();
  command->add_option("--bins", options->bins, "edges of the geodesic distance bins in metres; the first is the minimum")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--seed", options->seed, "seed of the draw")->capture_default_str();
  command->add_option("--goals", options->goals, "goal cells: any, or train / validation (task.goal_split)")
      ->check(CLI::IsMember(config::word_list<task::GoalSet>()))
      ->capture_default_str();
  command->footer(
      "The config gives the grid (sim.grid_size) and the task (task.success_distance, task.max_steps); `hernav eval`\n"
      "refuses the file under other values. Example:\n"
      "  hernav gen-scenes --category all --count 50 --seed 4 --out rooms/test > rooms/test.txt\n"
      "  hernav episodes --scene-list rooms/test.txt --per-room 5 --out rooms/test-episodes.json");
  command->callback([options] {
    Config config = options->config.load();
    const auto scenes = options->scene_list.empty()
                            ? std::vector<std::filesystem::path>(options->scenes.begin(), options->scenes.end())
                            : read_scene_list(options->scene_list);
    if (scenes.empty()) fail("episodes: give the rooms with --scene or --scene-list");
    config.sim.scenes.clear();
    for (const auto& s : scenes) config.sim.scenes.push_back({std::filesystem::absolute(s).string()});
    config.sim.pose_cache = false;  // only the grids are needed
    task::NavTask task(config.sim, config.task);
    task::EpisodeDrawConfig draw;
    draw.per_room = options->per_room;
    draw.bin_edges_m = options->bins;
    draw.seed = options->seed;
    draw.goals = *config::from_name<task::GoalSet>(options->goals);  // checked by IsMember
    const auto episodes = task::draw_episode_set(task, draw);
    task::write_episode_file(options->out, task, episodes, draw);
    std::cout << options->out << ": " << episodes.size() << " episodes in " << task.scene_count()
              << " rooms, CRC-32 " << task::crc32_hex(options->out) << "\n";
  });
}

}  // namespace hernav::cli
