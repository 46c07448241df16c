// The simulator an episode runs in: scenes loaded once, an agent placed at a grid pose, moved by
// actions under AI2-THOR's semantics (a blocked translation fails and leaves it where it was),
// and the camera frame of where it stands. The navigation task's rules — goals, success, what a
// collision does, time-outs — belong to task::NavTask, which steps this class.
#pragma once
#include <Eigen/Core>

#include <memory>
#include <vector>

#include "hernav/sim/frame_source.hpp"
#include "hernav/sim/render_device.hpp"
#include "hernav/sim/scene_world.hpp"
#include "hernav/sim/sim_config.hpp"

namespace hernav::sim {

// Where the agent stands.
struct AgentState {
  int scene = 0;  // index into the env's scene list
  int pose = 0;   // NavGrid pose index (cell * 4 + heading)
  int cell = 0;
  int heading = 0;
  Eigen::Vector2d position{0, 0};
};

// What an action did.
struct Move {
  bool moved = false;     // the pose changed (a turn or a successful translation)
  bool collided = false;  // a translation was blocked
};

class Env {
 public:
  // Loads every scene of config.scenes. Frames are rendered only when asked for.
  explicit Env(const SimConfig& config);
  // Shares already-loaded scenes (several envs, or an env per scene list).
  Env(const SimConfig& config, std::vector<std::shared_ptr<const SceneWorld>> worlds);
  ~Env();

  // Puts the agent at `pose` of scene `scene` (an Error when there is no such pose).
  const AgentState& place(int scene, int pose);
  // One action of the config's action set (an Error for another).
  Move step(Action action);
  const AgentState& state() const { return state_; }

  // The current pose's camera frame (the pose cache hands back a stored view).
  FrameView frame();
  FrameSource& frames(int scene);

  // The device frames are drawn on, made on the first frame request unless given before it by
  // use_render_device (an Error after it, or for a device made for another sim.renderer or
  // sim.render_threads).
  const std::shared_ptr<RenderDevice>& render_device();
  void use_render_device(std::shared_ptr<RenderDevice> device);

  int action_count() const { return action_count_; }
  int scene_count() const { return static_cast<int>(worlds_.size()); }
  const SceneWorld& world(int scene) const { return *worlds_[static_cast<std::size_t>(scene)]; }
  const std::vector<std::shared_ptr<const SceneWorld>>& worlds() const { return worlds_; }
  const SimConfig& config() const { return config_; }

 private:
  SimConfig config_;
  std::vector<std::shared_ptr<const SceneWorld>> worlds_;
  std::shared_ptr<RenderDevice> device_;  // made on the first frame request, or shared
  std::vector<std::unique_ptr<FrameSource>> frame_sources_;
  int action_count_;
  AgentState state_;
};

}  // namespace hernav::sim
