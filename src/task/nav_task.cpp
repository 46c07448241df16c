#include "hernav/task/nav_task.hpp"

#include "hernav/core/error.hpp"
#include "hernav/task/shortest_path.hpp"
#include "hernav/task/way_map.hpp"

namespace hernav::task {

NavTask::NavTask(const sim::SimConfig& sim, const TaskConfig& config) : env_(sim), rules_(config) { set_up(); }

NavTask::NavTask(const sim::SimConfig& sim, const TaskConfig& config,
                 std::vector<std::shared_ptr<const sim::SceneWorld>> worlds)
    : env_(sim, std::move(worlds)), rules_(config) {
  set_up();
}

void NavTask::set_up() {
  rules_.set_stop_index(env_.action_count());
  for (const auto& world : env_.worlds()) goal_cells_.push_back(split_goal_cells(*world->grid, config().goal_split));
  if (config().reward.distance == ShapingDistance::geodesic)
    rules_.set_geodesic_fields(std::make_shared<const GeodesicFields>(env_.worlds()));
}

EpisodeSpec NavTask::draw(Rng& rng, GoalSet goals) const {
  const int scene = static_cast<int>(rng.below(static_cast<std::uint64_t>(env_.scene_count())));
  const sim::NavGrid& grid = *env_.world(scene).grid;
  const std::vector<int>& candidates = goal_cells(scene).of(goals);
  const auto& file = env_.world(scene).scene.file;
  if (candidates.empty())
    fail(file.string(), ": no ", config::name_of(goals),
         " goal cell (task.goal_split.validation is 0, or the room is a single block)");
  // Rejection sampling; a scene where no two cells are far enough apart cannot make a task.
  for (int attempt = 0; attempt < 10000; ++attempt) {
    const int start = static_cast<int>(rng.below(static_cast<std::uint64_t>(grid.cell_count())));
    const int goal = candidates[rng.below(candidates.size())];
    if (rules_.reached(rules_.distance(scene, grid.position(start), grid.position(goal)))) continue;
    const int heading = static_cast<int>(rng.below(sim::kHeadings));
    return episode(scene, sim::NavGrid::pose_index(start, heading), goal);
  }
  fail(file.string(), ": no start and goal farther apart than task.success_distance");
}

EpisodeSpec NavTask::episode(int scene, int start_pose, int goal_cell, int previous_action) const {
  if (scene < 0 || scene >= env_.scene_count()) fail("reset: no scene ", scene);
  const sim::NavGrid& grid = *env_.world(scene).grid;
  if (start_pose < 0 || start_pose >= grid.pose_count() || goal_cell < 0 || goal_cell >= grid.cell_count())
    fail("reset: pose ", start_pose, " or goal cell ", goal_cell, " is not on the grid");
  if (previous_action < 0 || previous_action >= action_count())
    fail("reset: previous action ", previous_action, " is not one of the ", action_count(), " actions");
  EpisodeSpec e;
  e.scene = scene;
  e.start_pose = start_pose;
  e.goal_cell = goal_cell;
  e.goal = grid.position(goal_cell);
  const int start_cell = sim::NavGrid::pose_cell(start_pose);
  e.euclidean_m = rules_.distance(scene, grid.position(start_cell), e.goal);
  e.shortest_path_m = shortest_path_m(grid, scene, start_cell, e.goal, rules_);
  e.geodesic_m = geodesic_distance_m(grid, start_cell, goal_cell);
  e.previous_action = previous_action;
  return e;
}

void NavTask::begin(const EpisodeSpec& episode) {
  state_ = TaskState();
  state_.agent = env_.place(episode.scene, episode.start_pose);
  if (episode.goal_cell < 0 || episode.goal_cell >= env_.world(episode.scene).grid->cell_count())
    fail("reset: goal cell ", episode.goal_cell, " is not on the grid");
  state_.goal_cell = episode.goal_cell;
  state_.goal = episode.goal;
  state_.distance = rules_.distance(episode.scene, state_.agent.position, state_.goal);
  state_.previous_position = state_.agent.position;
  state_.previous_action = episode.previous_action;
  record_ = EpisodeRecord();
  record_.episode = episode;
  record_.poses.push_back(state_.agent.pose);
  way_seen_ = 0;
  started_ = true;
  over_ = false;
}

void NavTask::reset(Rng& rng, GoalSet goals) {
  EpisodeSpec e = draw(rng, goals);
  e.previous_action = static_cast<int>(rng.below(static_cast<std::uint64_t>(action_count())));
  begin(e);
}

TaskStep NavTask::step(int action) {
  if (!started_) fail("step: call reset before the first step");
  if (over_) fail("step: the episode is over; call reset first");
  if (action < 0 || action >= action_count())
    fail("step: action ", action, " is out of range: the ", config::name_of(env_.config().actions),
         " action set has actions 0..", action_count() - 1);
  const int scene = state_.agent.scene;
  const sim::AgentState before = state_.agent;
  const bool stopped = rules_.is_stop(action);  // STOP leaves the pose as it is
  const sim::Move move = stopped ? sim::Move{} : env_.step(static_cast<sim::Action>(action));
  state_.previous_position = before.position;
  state_.agent = env_.state();
  state_.distance = rules_.distance(scene, state_.agent.position, state_.goal);
  state_.previous_action = action;
  ++state_.steps;

  TaskStep out;
  out.collided = move.collided;
  out.moved = move.moved;
  out.reached = rules_.success(rules_.reached(state_.distance), stopped);
  out.reward = rules_.reward(scene, before.position, state_.agent.position, state_.goal, move.collided, stopped);
  out.terminated = rules_.terminal(rules_.reached(state_.distance), move.collided, stopped);
  out.truncated = !out.terminated && state_.steps >= config().max_steps;
  over_ = out.over();

  record_.actions.push_back(action);
  record_.poses.push_back(state_.agent.pose);
  record_.episode_return += out.reward;
  if (state_.agent.cell != before.cell) record_.path_m += env_.world(scene).grid->grid_size();
  if (move.collided && !record_.collision) record_.first_collision_step = state_.steps;
  record_.collision = record_.collision || move.collided;
  if (over_) {
    record_.success = out.reached;
    record_.timeout = out.truncated;
    record_.stopped_away = stopped && !out.reached;
    record_.steps = state_.steps;
  }
  return out;
}

void NavTask::observe(const ObservationLayout& layout, const LatentTable& latents, float* out) const {
  const sim::AgentState& a = state_.agent;
  float visits[kVisitInputs];
  if (layout.visits > 0) {
    // The episode's path as the replay keeps it (rl/replay.cpp): the position of every pose so far.
    const sim::NavGrid& grid = *env_.world(a.scene).grid;
    std::vector<Eigen::Vector2f> path;
    path.reserve(record_.poses.size());
    for (const int pose : record_.poses) path.push_back(grid.position(sim::NavGrid::pose_cell(pose)).cast<float>());
    write_visits(path.data(), static_cast<int>(path.size()), a.heading, layout.cell_m, visits);
  }
  float way[kWayInputs];
  if (layout.way > 0) write_way(latents, layout.cell_m, layout.success_m, way);
  write_observation(layout, latents.code(a.scene, a.pose), a.position.cast<float>(), a.heading, state_.goal.cast<float>(),
                    state_.previous_action, out, layout.visits > 0 ? visits : nullptr, layout.way > 0 ? way : nullptr);
}

void NavTask::write_way(const LatentTable& latents, float cell_m, float success_m, float* out) const {
  // The map as the replay builds it (rl/replay.cpp): each pose's closed moves and the moves that
  // collided (a translation that left the pose as it was), added as the episode goes.
  const sim::AgentState& a = state_.agent;
  const sim::NavGrid& grid = *env_.world(a.scene).grid;
  const auto position_of = [&](int pose) -> Eigen::Vector2f { return grid.position(sim::NavGrid::pose_cell(pose)).cast<float>(); };
  const std::vector<int>& poses = record_.poses;
  if (way_seen_ == 0) way_map_.begin(position_of(poses.front()), cell_m);
  for (; way_seen_ < poses.size(); ++way_seen_) {
    const int t = static_cast<int>(way_seen_);
    if (t > 0) {
      const int action = record_.actions[static_cast<std::size_t>(t - 1)];
      const int before = poses[static_cast<std::size_t>(t - 1)];
      const int direction = move_direction(action, sim::NavGrid::pose_heading(before));
      if (!rules_.is_stop(action) && direction >= 0 && poses[way_seen_] == before)
        way_map_.collided(position_of(before), direction, t);
    }
    way_map_.see(position_of(poses[way_seen_]), latents.closed_moves(a.scene, poses[way_seen_]), t);
  }
  way_map_.write_way(a.position.cast<float>(), a.heading, state_.goal.cast<float>(), success_m,
                     static_cast<int>(poses.size()) - 1, out);
}

}  // namespace hernav::task
