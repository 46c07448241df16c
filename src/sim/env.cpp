#include "hernav/sim/env.hpp"

#include "hernav/core/error.hpp"

namespace hernav::sim {

static_assert(action_count(ActionSet::core) == kCoreActions && action_count(ActionSet::extended) == kExtendedActions);

namespace {

std::vector<std::shared_ptr<const SceneWorld>> load_all(const SimConfig& config) {
  if (config.scenes.empty()) fail("sim.scenes: no scene given (a list of scene.yaml files)");
  std::vector<std::shared_ptr<const SceneWorld>> worlds;
  for (const auto& path : config.scenes) worlds.push_back(load_scene_world(path.path(), config));
  return worlds;
}

}  // namespace

Env::Env(const SimConfig& config) : Env(config, load_all(config)) {}

Env::Env(const SimConfig& config, std::vector<std::shared_ptr<const SceneWorld>> worlds)
    : config_(config),
      worlds_(std::move(worlds)),
      frame_sources_(worlds_.size()),
      action_count_(sim::action_count(config.actions)) {
  if (worlds_.empty()) fail("sim.scenes: no scene given");
}

Env::~Env() {
  frame_sources_.clear();  // renderers go before their GL context (a shared device may stay)
}

const AgentState& Env::place(int scene, int pose) {
  if (scene < 0 || scene >= scene_count()) fail("reset: no scene ", scene);
  const NavGrid& grid = *worlds_[static_cast<std::size_t>(scene)]->grid;
  if (pose < 0 || pose >= grid.pose_count()) fail("reset: pose ", pose, " is not on the grid");
  state_.scene = scene;
  state_.pose = pose;
  state_.cell = NavGrid::pose_cell(pose);
  state_.heading = NavGrid::pose_heading(pose);
  state_.position = grid.position(state_.cell);
  return state_;
}

Move Env::step(Action action) {
  if (static_cast<int>(action) >= action_count_)
    fail("step: action ", action_name(action), " is not in the ", config::name_of(config_.actions), " action set");
  const NavGrid& grid = *worlds_[static_cast<std::size_t>(state_.scene)]->grid;
  const NavGrid::Transition t = grid.apply(state_.pose, action);
  Move move;
  move.collided = t.collided;
  move.moved = t.pose != state_.pose;
  place(state_.scene, t.pose);
  return move;
}

FrameSource& Env::frames(int scene) {
  auto& source = frame_sources_[static_cast<std::size_t>(scene)];
  if (!source) {
    const RenderDevice& device = *render_device();
    const auto& world = worlds_[static_cast<std::size_t>(scene)];
    source = std::make_unique<FrameSource>(device.context(), world, config_.camera,
                                           randomized_appearance(world->scene, config_.camera, config_.randomize),
                                           config_.pose_cache, device.helper());
  }
  return *source;
}

const std::shared_ptr<RenderDevice>& Env::render_device() {
  if (!device_) device_ = std::make_shared<RenderDevice>(config_);
  return device_;
}

void Env::use_render_device(std::shared_ptr<RenderDevice> device) {
  if (!device) fail("use_render_device: no device");
  if (device_) fail("use_render_device: this env has drawn on a device of its own already");
  if (device->platform() != config_.renderer || device->render_threads() != config_.render_threads)
    fail("use_render_device: the device was made for sim.renderer ", config::name_of(device->platform()),
         " and sim.render_threads ", device->render_threads(), ", this env has ", config::name_of(config_.renderer),
         " and ", config_.render_threads);
  device_ = std::move(device);
}

FrameView Env::frame() { return frames(state_.scene).frame(state_.pose); }

}  // namespace hernav::sim
