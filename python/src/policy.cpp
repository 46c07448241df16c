#include "policy.hpp"

#include <algorithm>

#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "hernav/nn/precision.hpp"
#include "hernav/rl/agent_checkpoint.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "task.hpp"

namespace hernav::python {

Encoder::Encoder(const std::filesystem::path& run_dir) : Encoder(run_config(run_dir), run_dir) {}

Encoder::Encoder(const pipeline::Config& config, const std::filesystem::path& run_dir)
    : encoder_(std::make_unique<ae::FrozenEncoder>(run_encoder(config, run_dir),
                                                   nn::inference_precision(config.precision))) {}

void Encoder::encode(const std::uint8_t* frames, int count, int width, int height, float* out) {
  const std::size_t bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3;
  std::vector<const std::uint8_t*> batch;
  constexpr int kBatch = 64;  // bounds the encoder's activations, whatever `count` is
  for (int begin = 0; begin < count; begin += kBatch) {
    batch.clear();
    for (int i = begin; i < std::min(count, begin + kBatch); ++i) batch.push_back(frames + bytes * static_cast<std::size_t>(i));
    encoder_->encode(batch, width, height, out + static_cast<std::size_t>(begin) * static_cast<std::size_t>(latent_size()));
  }
}

Policy::Policy(const std::filesystem::path& run_dir, const std::filesystem::path& checkpoint)
    : Policy(run_config(run_dir), run_dir, checkpoint) {}

Policy::Policy(const pipeline::Config& config, const std::filesystem::path& run_dir,
               const std::filesystem::path& checkpoint)
    : encoder_(config, run_dir) {
  const rl::NetworkConfig network =
      rl::network_for(config.rl, encoder_.latent_size(), config.task.action_count(sim::action_count(config.sim.actions)));
  const std::filesystem::path file = checkpoint.empty() ? RunFiles(run_dir).agent_latest() : checkpoint;
  if (!is_file(file)) fail(file.string(), ": agent checkpoint not found (run `hernav train` first)");
  network_ = std::make_unique<rl::DrqnNetwork>(network, 1);
  rl::load_agent_network(nn::Checkpoint::load(file), file.string(), *network_, latent_transform_);
  network_->set_precision(nn::inference_precision(config.precision));
  layout_ = rl::layout_for(network, config.sim.grid_size, config.task.success_distance);
  x_.resize({1, 1, layout_.size()});
  h_.resize({1, network.lstm_units});
  c_.resize({1, network.lstm_units});
  depth_strip_ = config.rl.depth_strip;
  way_geometry_ = task::way_geometry(config.sim);
  sim_actions_ = sim::action_count(config.sim.actions);
  code_.resize(static_cast<std::size_t>(layout_.latent + layout_.depth));
  frame_code_.resize(static_cast<std::size_t>(encoder_.latent_size()));
  q_.resize(static_cast<std::size_t>(layout_.actions));
  begin_episode(0);
}

void Policy::begin_episode(int previous_action) {
  if (previous_action < 0 || previous_action >= layout_.actions)
    fail("reset: previous action ", previous_action, " is out of range 0..", layout_.actions - 1);
  h_.zero();
  c_.zero();
  path_.clear();
  previous_action_ = previous_action;
}

int Policy::act(const float* latent, const Eigen::Vector2f& position, int heading, const Eigen::Vector2f& goal,
                const float* depth, int width, int height) {
  if (sees_depth() && !depth) fail("act: this agent sees depth (a depth strip or the map's way); make the env with depth=True");
  latent_transform_.apply(latent, encoder_.latent_size(), code_.data());
  if (layout_.depth > 0) task::pool_depth_strip(depth, width, height, depth_strip_, code_.data() + layout_.latent);
  path_.push_back(position);
  float visits[task::kVisitInputs];
  if (layout_.visits > 0) task::write_visits(path_.data(), static_cast<int>(path_.size()), heading, layout_.cell_m, visits);
  float way[task::kWayInputs];
  if (layout_.way > 0) {
    // The map as NavTask::observe builds it; a translation that left the agent where it was collided.
    if (width != way_geometry_.width || height != way_geometry_.height)
      fail("act: a ", width, " x ", height, " depth image for the agent's ", way_geometry_.width, " x ",
           way_geometry_.height, " camera");
    if (path_.size() == 1) way_map_.begin(position, layout_.cell_m);
    const std::size_t t = path_.size() - 1;
    const int direction = task::move_direction(previous_action_, previous_heading_);
    const int step = static_cast<int>(t);
    if (t > 0 && previous_action_ < sim_actions_ && direction >= 0 && path_[t] == path_[t - 1])
      way_map_.collided(path_[t - 1], direction, step);
    task::closed_moves(depth, heading, way_geometry_, closed_);
    way_map_.see(position, closed_, step);
    way_map_.write_way(position, heading, goal, layout_.success_m, step, way);
  }
  previous_heading_ = heading;
  task::write_observation(layout_, code_.data(), position, heading, goal, previous_action_, x_.data(),
                          layout_.visits > 0 ? visits : nullptr, layout_.way > 0 ? way : nullptr);
  const nn::Tensor<float>& q = network_->forward(x_, &h_, &c_);
  std::copy_n(network_->lstm().final_h().data(), h_.size(), h_.data());
  std::copy_n(network_->lstm().final_c().data(), c_.size(), c_.data());
  std::copy_n(q.data(), q_.size(), q_.data());
  previous_action_ = static_cast<int>(std::max_element(q_.begin(), q_.end()) - q_.begin());
  return previous_action_;
}

int Policy::act_frame(const std::uint8_t* rgb, int width, int height, const Eigen::Vector2f& position, int heading,
                      const Eigen::Vector2f& goal, const float* depth) {
  encoder_.encode(rgb, 1, width, height, frame_code_.data());
  return act(frame_code_.data(), position, heading, goal, depth, width, height);
}

}  // namespace hernav::python
