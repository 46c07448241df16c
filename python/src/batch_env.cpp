#include "batch_env.hpp"

#include <algorithm>
#include <numeric>

#include "hernav/core/error.hpp"

namespace hernav::python {

BatchEnv::BatchEnv(std::shared_ptr<Task> task, int count) : task_(std::move(task)) {
  if (count < 1) fail("VectorEnv: num_envs must be at least 1, got ", count);
  for (int i = 0; i < count; ++i) envs_.push_back(std::make_unique<TaskEnv>(task_));
}

void BatchEnv::reset(std::optional<std::uint64_t> seed, const BatchOutput& out) {
  for (int i = 0; i < count(); ++i) {
    env(i).reset(seed ? std::optional<std::uint64_t>(*seed + static_cast<std::uint64_t>(i)) : std::nullopt);
    write_observation(i, out);
    if (out.reward) out.reward[i] = 0;
    if (out.terminated) out.terminated[i] = false;
    if (out.truncated) out.truncated[i] = false;
    if (out.success) out.success[i] = false;
    if (out.collision) out.collision[i] = false;
    if (out.reset) out.reset[i] = true;
  }
  write_frames(out);
}

void BatchEnv::step(const std::int64_t* actions, const BatchOutput& out) {
  // Check every action first, so a bad one leaves no env stepped.
  const int n = task_->action_count();
  for (int i = 0; i < count(); ++i)
    if (!env(i).episodes().over() && (actions[i] < 0 || actions[i] >= n))
      fail("step: action ", actions[i], " of env ", i, " is out of range 0..", n - 1);
  for (int i = 0; i < count(); ++i) {
    TaskEnv& e = env(i);
    task::TaskStep r;
    const bool restart = e.episodes().over();
    if (restart) {
      e.reset(std::nullopt);
    } else {
      r = e.step(static_cast<int>(actions[i]));
    }
    write_observation(i, out);
    if (out.reward) out.reward[i] = r.reward;
    if (out.terminated) out.terminated[i] = r.terminated;
    if (out.truncated) out.truncated[i] = r.truncated;
    if (out.success) out.success[i] = r.reached;
    if (out.collision) out.collision[i] = r.collided;
    if (out.reset) out.reset[i] = restart;
  }
  write_frames(out);
}

void BatchEnv::write_observation(int i, const BatchOutput& out) {
  TaskEnv& e = env(i);
  const task::TaskState& o = e.state();
  const auto row = static_cast<std::size_t>(i);
  if (out.latent) {
    const auto dim = static_cast<std::size_t>(task_->latent_size());
    std::copy_n(e.latent(), dim, out.latent + row * dim);
  }
  if (out.position) out.position[2 * row] = o.agent.position.x(), out.position[2 * row + 1] = o.agent.position.y();
  if (out.goal) out.goal[2 * row] = o.goal.x(), out.goal[2 * row + 1] = o.goal.y();
  if (out.previous_action) out.previous_action[i] = o.previous_action;
  if (out.distance) out.distance[i] = o.distance;
  if (out.shortest_path_m) out.shortest_path_m[i] = e.episodes().record().episode.shortest_path_m;
}

void BatchEnv::write_frames(const BatchOutput& out) {
  if (!out.rgb && !out.depth) return;
  // Every env's frame asked for at once, per scene: live, they are all drawn before any is read,
  // so rendering overlaps instead of each frame waiting for its own read.
  std::vector<int> rows(static_cast<std::size_t>(count()));
  std::iota(rows.begin(), rows.end(), 0);
  std::stable_sort(rows.begin(), rows.end(),
                   [&](int a, int b) { return env(a).state().agent.scene < env(b).state().agent.scene; });
  std::vector<int> poses;
  for (std::size_t first = 0; first < rows.size();) {
    const int scene = env(rows[first]).state().agent.scene;
    std::size_t last = first;
    poses.clear();
    for (; last < rows.size() && env(rows[last]).state().agent.scene == scene; ++last)
      poses.push_back(env(rows[last]).state().agent.pose);
    sim::FrameSource& source = task_->frames().frames(scene);
    const std::size_t pixels = static_cast<std::size_t>(source.width()) * static_cast<std::size_t>(source.height());
    if (out.rgb) {
      // Live frames are read straight into the output arrays.
      std::vector<std::uint8_t*> rgb;
      std::vector<float*> depth;
      for (std::size_t k = first; k < last; ++k) {
        const auto row = static_cast<std::size_t>(rows[k]);
        rgb.push_back(out.rgb + row * pixels * 3);
        depth.push_back(out.depth ? out.depth + row * pixels : nullptr);
      }
      source.frames_into(poses, rgb, depth);
    } else {
      const std::vector<sim::FrameView> views = source.frames(poses);
      for (std::size_t k = 0; k < views.size(); ++k)
        std::copy_n(views[k].depth, pixels, out.depth + static_cast<std::size_t>(rows[first + k]) * pixels);
    }
    first = last;
  }
}

}  // namespace hernav::python
