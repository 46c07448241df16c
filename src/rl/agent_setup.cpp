#include "hernav/rl/agent_setup.hpp"

namespace hernav::rl {

NetworkConfig network_for(const RlConfig& rl, int latent, int actions) {
  NetworkConfig n = rl.network;
  n.latent = rl.train.latent_components > 0 ? rl.train.latent_components : latent;
  n.position = rl.positions() ? 2 : 0;
  n.goal = 2;
  n.actions = actions;
  return n;
}

ObservationLayout layout_for(const NetworkConfig& network) {
  return ObservationLayout{network.latent, network.position > 0, network.actions};
}

TaskRules rules_for(const sim::SimConfig& sim, const RlConfig& rl) {
  return TaskRules{sim.success_distance, sim.collision_ends_episode, rl.reward};
}

std::filesystem::path agent_checkpoint(const std::filesystem::path& run_dir) { return run_dir / "agent_latest.ckpt"; }

std::filesystem::path agent_rank_checkpoint(const std::filesystem::path& run_dir, int rank) {
  return rank == 0 ? agent_checkpoint(run_dir) : run_dir / ("agent_latest.rank" + std::to_string(rank) + ".ckpt");
}

std::filesystem::path encoder_checkpoint(const RlConfig& rl, const std::filesystem::path& run_dir) {
  return rl.train.encoder.empty() ? run_dir / "ae_best.ckpt" : rl.train.encoder.path();
}

sim::SimConfig evaluation_config(const sim::SimConfig& sim, const RlConfig& rl,
                                 const std::vector<std::filesystem::path>& scenes) {
  sim::SimConfig config = sim;
  config.collision_ends_episode = true;
  if (!scenes.empty()) {
    config.scenes.clear();
    for (const auto& s : scenes) config.scenes.push_back({std::filesystem::absolute(s).string()});
  } else if (!rl.eval.scenes.empty()) {
    config.scenes = rl.eval.scenes;
  }
  return config;
}

LatentTable encode_scenes(sim::Env& env, ae::FrozenEncoder& encoder, const LatentTransform& transform) {
  LatentTable table(encoder.latent_size());
  encode_all_poses(env, encoder, table);
  return transform.empty() ? table : transform.apply(table);
}

}  // namespace hernav::rl
