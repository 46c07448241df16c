#include "hernav/sim/env.hpp"

#include "hernav/core/error.hpp"

namespace hernav::sim {

static_assert(action_count(ActionSet::core) == kCoreActions && action_count(ActionSet::extended) == kExtendedActions);

namespace {
// 0.36 m is exactly two cells of 0.18 m; floating-point positions must not miss it.
constexpr double kDistanceTolerance = 1e-6;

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
  for (const auto& world : worlds_) goal_cells_.push_back(split_goal_cells(*world->grid, config_.goal_split));
}

Env::~Env() {
  frame_sources_.clear();  // renderers go before their GL context
}

bool Env::reached(double distance) const { return distance <= config_.success_distance + kDistanceTolerance; }

Observation Env::observe(int pose) const {
  Observation o = observation_;
  const NavGrid& grid = *worlds_[static_cast<std::size_t>(o.scene)]->grid;
  o.pose = pose;
  o.cell = NavGrid::pose_cell(pose);
  o.heading = NavGrid::pose_heading(pose);
  o.position = grid.position(o.cell);
  o.distance = (o.position - o.goal).norm();
  return o;
}

Observation Env::reset(Rng& rng, GoalSet goals) {
  const int scene = static_cast<int>(rng.below(worlds_.size()));
  const NavGrid& grid = *worlds_[static_cast<std::size_t>(scene)]->grid;
  const std::vector<int>& goal_cells = goal_cells_[static_cast<std::size_t>(scene)].of(goals);
  const auto& file = worlds_[static_cast<std::size_t>(scene)]->scene.file;
  if (goal_cells.empty())
    fail(file.string(), ": no ", config::name_of(goals),
         " goal cell (sim.goal_split.validation is 0, or the room is a single block)");
  // Rejection sampling; a scene where no two cells are far enough apart cannot make a task.
  for (int attempt = 0; attempt < 10000; ++attempt) {
    const int start = static_cast<int>(rng.below(static_cast<std::uint64_t>(grid.cell_count())));
    const int goal = goal_cells[rng.below(goal_cells.size())];
    if (reached((grid.position(start) - grid.position(goal)).norm())) continue;
    const int heading = static_cast<int>(rng.below(kHeadings));
    return reset_to(scene, NavGrid::pose_index(start, heading), goal);
  }
  fail(file.string(), ": no start and goal farther apart than sim.success_distance");
}

Observation Env::reset_to(int scene, int pose, int goal_cell) {
  if (scene < 0 || scene >= scene_count()) fail("reset: no scene ", scene);
  const NavGrid& grid = *worlds_[static_cast<std::size_t>(scene)]->grid;
  if (pose < 0 || pose >= grid.pose_count() || goal_cell < 0 || goal_cell >= grid.cell_count())
    fail("reset: pose ", pose, " or goal cell ", goal_cell, " is not on the grid");
  observation_.scene = scene;
  observation_.goal_cell = goal_cell;
  observation_.goal = grid.position(goal_cell);
  observation_ = observe(pose);
  steps_ = 0;
  over_ = false;
  return observation_;
}

StepResult Env::step(Action action) {
  if (over_) fail("step: the episode is over; call reset first");
  if (static_cast<int>(action) >= action_count_)
    fail("step: action ", action_name(action), " is not in the ", config::name_of(config_.actions), " action set");
  const NavGrid& grid = *worlds_[static_cast<std::size_t>(observation_.scene)]->grid;
  StepResult result;
  result.previous_distance = observation_.distance;
  const NavGrid::Transition t = grid.apply(observation_.pose, action);
  result.collided = t.collided;
  result.moved = t.pose != observation_.pose;
  observation_ = observe(t.pose);
  result.observation = observation_;
  result.steps = ++steps_;
  result.reached = reached(observation_.distance);
  result.done = result.reached || (result.collided && config_.collision_ends_episode);
  result.timed_out = !result.done && steps_ >= config_.max_steps;
  over_ = result.over();
  return result;
}

FrameSource& Env::frames(int scene) {
  auto& source = frame_sources_[static_cast<std::size_t>(scene)];
  if (!source) {
    if (!context_) {
      context_ = std::make_unique<GlContext>(config_.renderer);
      if (config_.render_threads > 1) helper_ = RenderThread::open_beside(*context_);
    }
    const auto& world = worlds_[static_cast<std::size_t>(scene)];
    source = std::make_unique<FrameSource>(*context_, world, config_.camera,
                                           randomized_appearance(world->scene, config_.camera, config_.randomize),
                                           config_.pose_cache, helper_.get());
  }
  return *source;
}

FrameView Env::frame() { return frames(observation_.scene).frame(observation_.pose); }

}  // namespace hernav::sim
