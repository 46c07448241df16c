#include "task.hpp"

#include <algorithm>
#include <limits>
#include <random>

#include "hernav/ae/encoder.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "hernav/rl/agent_checkpoint.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "hernav/rl/latent_transform.hpp"

namespace hernav::python {

pipeline::Config run_config(const std::filesystem::path& run_dir) {
  const std::filesystem::path file = RunFiles(run_dir).config();
  if (!is_file(file))
    fail(run_dir.string(), ": not a run folder (no ", file.filename().string(), "; run `hernav train` there first)");
  return pipeline::load_config(file.string(), {});
}

std::filesystem::path run_encoder(const pipeline::Config& config, const std::filesystem::path& run_dir) {
  const std::filesystem::path file = rl::encoder_checkpoint(config.rl, run_dir);
  if (!is_file(file)) fail(file.string(), ": encoder checkpoint not found (run `hernav train-ae` first)");
  return file;
}

Task::Task(const std::string& config_file, const std::vector<std::string>& overrides,
           const std::filesystem::path& latents_from, Codes codes)
    : config_(pipeline::load_config(config_file, overrides)),
      frames_(std::make_unique<sim::Env>(config_.sim)),
      rules_(config_.task) {
  rules_.set_stop_index(frames_->action_count());
  low_.setConstant(std::numeric_limits<double>::infinity());
  high_ = -low_;
  for (const auto& world : frames_->worlds())
    for (int cell = 0; cell < world->grid->cell_count(); ++cell) {
      low_ = low_.cwiseMin(world->grid->position(cell));
      high_ = high_.cwiseMax(world->grid->position(cell));
    }
  if (latents_from.empty()) return;
  const pipeline::Config run = run_config(latents_from);
  // The agent's depth strip after each code, and its map's way's closed moves, so that a peer sees
  // what the run's agent saw: both come from the depth image.
  if ((run.rl.depth_strip.on() || run.rl.map_way) && !config_.sim.camera.depth)
    fail("latents_from: ", latents_from.string(),
         "'s agent sees depth (a depth strip or the map's way); make the env with depth=True");
  rl::LatentTransform transform;
  if (codes == Codes::agent) {
    const std::filesystem::path file = RunFiles(latents_from).agent_latest();
    if (!is_file(file)) fail(file.string(), ": agent checkpoint not found (agent_codes needs a trained run)");
    transform = rl::read_latent_transform(nn::Checkpoint::load(file), file.string());
  }
  ae::FrozenEncoder encoder(run_encoder(run, latents_from), nn::inference_precision(run.precision));
  latents_ = std::make_unique<task::LatentTable>(rl::encode_scenes(
      *frames_, encoder, transform, run.rl.train.latent_cache.path(), run.rl.depth_strip, run.rl.map_way));
  if (codes == Codes::standardized)
    *latents_ = rl::LatentTransform::fit(*latents_, latents_->scenes(), true, 0).apply(*latents_);
  const auto dim = static_cast<std::size_t>(latents_->dim());
  latent_low_.assign(dim, std::numeric_limits<float>::infinity());
  latent_high_.assign(dim, -std::numeric_limits<float>::infinity());
  for (int s = 0; s < latents_->scenes(); ++s)
    for (int p = 0; p < latents_->poses(s); ++p)
      for (std::size_t d = 0; d < dim; ++d) {
        latent_low_[d] = std::min(latent_low_[d], latents_->code(s, p)[d]);
        latent_high_[d] = std::max(latent_high_[d], latents_->code(s, p)[d]);
      }
}

void Task::fill_pose_cache() {
  for (int s = 0; s < frames_->scene_count(); ++s) frames_->frames(s).fill_cache();
}

TaskEnv::TaskEnv(std::shared_ptr<Task> task)
    : task_(std::move(task)), episodes_(task_->config().sim, task_->config().task, task_->worlds()) {}

void TaskEnv::reset(std::optional<std::uint64_t> seed, int scene, int start_pose, int goal_cell,
                    const std::string& goals, int previous_action) {
  const auto goal_set = config::from_name<task::GoalSet>(goals);
  if (!goal_set) fail("reset: goals: expected train, validation or any, got '", goals, "'");
  if (seed) {
    rng_ = Rng(*seed);
  } else if (!episodes_.started()) {
    rng_ = Rng((static_cast<std::uint64_t>(std::random_device{}()) << 32) ^ std::random_device{}());
  }
  if (start_pose >= 0 || goal_cell >= 0) {
    if (start_pose < 0 || goal_cell < 0) fail("reset: give both start_pose and goal_cell, or neither");
    const int actions = episodes_.action_count();
    if (previous_action >= actions) fail("reset: previous_action: expected 0..", actions - 1, ", got ", previous_action);
    const int drawn = static_cast<int>(rng_.below(static_cast<std::uint64_t>(actions)));
    episodes_.begin(episodes_.episode(scene < 0 ? 0 : scene, start_pose, goal_cell,
                                      previous_action >= 0 ? previous_action : drawn));
  } else {
    episodes_.reset(rng_, *goal_set);
  }
}

sim::FrameView TaskEnv::frame() {
  const sim::AgentState& a = state().agent;
  return task_->frames().frames(a.scene).frame(a.pose);
}

void TaskEnv::way(float* out) const {
  if (!task_->has_way()) fail("way: this environment's latents_from run has no map's way (rl.map_way)");
  episodes_.write_way(task_->latents(), static_cast<float>(task_->config().sim.grid_size),
                      static_cast<float>(task_->rules().success_distance()), out);
}

const float* TaskEnv::latent() const {
  if (!task_->has_latents()) fail("latent: this environment was made without latents_from (a run folder)");
  const sim::AgentState& a = state().agent;
  return task_->latent(a.scene, a.pose);
}

}  // namespace hernav::python
