// `hernav eval`: greedy episodes of a trained agent (the run's latest checkpoint by default),
// on its own scenes or others it never saw, with metrics and figures written into the run folder.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hernav/nn/precision.hpp"
#include "hernav/rl/evaluation.hpp"
#include "hernav/rl/rl_config.hpp"
#include "hernav/sim/sim_config.hpp"
#include "hernav/task/measures.hpp"
#include "hernav/task/task_config.hpp"

namespace hernav::rl {

struct EvalRequest {
  std::filesystem::path checkpoint;          // empty: the run folder's latest agent checkpoint
  std::vector<std::filesystem::path> scenes;  // empty: rl.eval.scenes, else sim.scenes
  int episodes = 0;                           // 0: rl.eval.episodes
  std::optional<task::GoalSet> goals;         // none: rl.eval.goals
  std::filesystem::path output;               // figures and eval.json; empty: <run_dir>/eval
  nn::Precision precision = nn::Precision::fp32;  // the Q-network's products (resolved)
};

struct EvalResult {
  task::EvalMetrics metrics;
  task::GoalSet goals = task::GoalSet::train;  // the goals its episodes drew
  std::vector<task::EpisodeRecord> outcomes;
  std::filesystem::path output;
  // What was evaluated, as eval.json's "used" says: the agent and encoder checkpoints and the ids
  // of the runs that wrote them (empty for checkpoints from before run ids).
  std::filesystem::path agent, encoder;
  std::string agent_run, encoder_run;
};

EvalResult evaluate_run(const sim::SimConfig& sim, const task::TaskConfig& task, const RlConfig& rl,
                        const std::filesystem::path& run_dir, const EvalRequest& request);

}  // namespace hernav::rl
