#include "hernav/pipeline/config.hpp"

#include <cstdlib>

#include "hernav/core/error.hpp"

namespace hernav::pipeline {

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("HERNAV_DATA_DIR"); env && *env) return env;
  return HERNAV_SOURCE_DIR;
}

Config load_config(const std::string& file, const std::vector<std::string>& overrides) {
  const std::filesystem::path path = file.empty() ? data_dir() / "configs" / "default.yaml" : std::filesystem::path(file);
  auto document = config::Document::load(path, overrides);
  // The episode's rules had no section of their own before the task module (sim.* and rl.reward).
  for (const char* key : {"success_distance", "max_steps", "collision_ends_episode", "goal_split"})
    document.move_key(std::string("sim.") + key, std::string("task.") + key);
  document.move_key("rl.reward", "task.reward");
  Config config;
  document.read_into(config);
  // The agent's depth strip and the map's way (rl.map_way) read the camera's depth image.
  if (config.rl.depth_strip.on() || config.rl.map_way) config.sim.camera.depth = true;
  return config;
}

}  // namespace hernav::pipeline
