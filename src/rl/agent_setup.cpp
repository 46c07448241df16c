#include "hernav/rl/agent_setup.hpp"

#include "hernav/core/run_files.hpp"
#include "hernav/task/way_map.hpp"

namespace hernav::rl {

NetworkConfig network_for(const RlConfig& rl, int latent, int actions) {
  NetworkConfig n = rl.network;
  n.latent = rl.train.latent_components > 0 ? rl.train.latent_components : latent;
  n.depth = rl.depth_strip.size();
  n.visits = rl.visit_memory ? task::kVisitInputs : 0;
  n.way = rl.map_way ? task::kWayInputs : 0;
  n.position = rl.positions() ? 2 : 0;
  n.goal = task::goal_input_size(rl.goal_frame);
  n.image = rl.images();
  n.actions = actions;
  return n;
}

task::ObservationLayout layout_for(const NetworkConfig& network, double cell_m, double success_m) {
  // The goal's input size says its frame (network_for sets it from rl.goal_frame).
  const auto frame = network.goal == task::goal_input_size(task::GoalFrame::agent) ? task::GoalFrame::agent
                                                                                    : task::GoalFrame::world;
  return task::ObservationLayout{network.latent, network.position > 0, network.actions,       frame,
                                 network.image,  network.depth,         network.visits,        static_cast<float>(cell_m),
                                 network.way,    static_cast<float>(success_m)};
}

std::filesystem::path encoder_checkpoint(const RlConfig& rl, const std::filesystem::path& run_dir) {
  return rl.train.encoder.empty() ? RunFiles(run_dir).ae_best() : rl.train.encoder.path();
}

sim::SimConfig evaluation_scenes(const sim::SimConfig& sim, const RlConfig& rl,
                                 const std::vector<std::filesystem::path>& scenes) {
  sim::SimConfig config = sim;
  if (!scenes.empty()) {
    config.scenes.clear();
    for (const auto& s : scenes) config.scenes.push_back({std::filesystem::absolute(s).string()});
  } else if (!rl.eval.scenes.empty()) {
    config.scenes = rl.eval.scenes;
  }
  return config;
}

task::LatentTable encode_scenes(sim::Env& env, ae::FrozenEncoder& encoder, const LatentTransform& transform,
                                const std::filesystem::path& cache, const task::DepthStripConfig& strip,
                                bool map_way) {
  task::LatentTable table(encoder.latent_size());
  encode_all_poses(env, encoder, table, cache);
  return with_closed_moves(
      env, with_depth_strips(env, transform.empty() ? std::move(table) : transform.apply(table), strip, cache), map_way,
      cache);
}

task::LatentTable with_depth_strips(sim::Env& env, task::LatentTable codes, const task::DepthStripConfig& strip,
                                    const std::filesystem::path& cache) {
  if (!strip.on()) return codes;
  task::LatentTable strips(strip.size());
  strip_all_poses(env, strip, strips, cache);
  return task::join_columns(codes, strips);
}

task::LatentTable with_closed_moves(sim::Env& env, task::LatentTable codes, bool map_way,
                                    const std::filesystem::path& cache) {
  if (map_way) close_all_poses(env, codes, cache);
  return codes;
}

}  // namespace hernav::rl
