// Everything about one scene that does not change during an episode: its geometry, its
// obstacles in Bullet and the reachable grid built from them.
#pragma once
#include <filesystem>
#include <memory>

#include "hernav/sim/collision_world.hpp"
#include "hernav/sim/nav_grid.hpp"
#include "hernav/sim/scene.hpp"
#include "hernav/sim/sim_config.hpp"

namespace hernav::sim {

struct SceneWorld {
  Scene scene;
  std::unique_ptr<CollisionWorld> collision;
  std::unique_ptr<NavGrid> grid;
};

std::shared_ptr<const SceneWorld> load_scene_world(const std::filesystem::path& scene_yaml, const SimConfig& config);

}  // namespace hernav::sim
