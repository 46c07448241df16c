#include "hernav/sim/scene_world.hpp"

namespace hernav::sim {

std::shared_ptr<const SceneWorld> load_scene_world(const std::filesystem::path& scene_yaml, const SimConfig& config) {
  auto world = std::make_shared<SceneWorld>();
  world->scene = load_scene(scene_yaml);
  world->collision = std::make_unique<CollisionWorld>(world->scene, config.agent_radius, config.agent_height);
  world->grid = std::make_unique<NavGrid>(world->scene, *world->collision, config.grid_size);
  return world;
}

}  // namespace hernav::sim
