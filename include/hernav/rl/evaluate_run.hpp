// `hernav eval`: greedy episodes of a trained agent (the run's latest checkpoint by default),
// on its own scenes, others it never saw or an episodes file's, played once with collisions not
// ending them and measured under both collision rules (rl/evaluation.hpp). Writes eval.json (the
// thesis's rule's metrics, the other rule's under "collisions_not_fatal"), episodes.csv (a row per
// episode) and figures into the run folder's eval/ or request.output.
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
  // An episodes file (`hernav episodes`): its episodes in its scenes, instead of the three above.
  std::filesystem::path episodes_file;
  std::filesystem::path output;               // figures and eval.json; empty: <run_dir>/eval
  nn::Precision precision = nn::Precision::fp32;  // the Q-network's products (resolved)
};

struct EvalResult {
  task::EvalMetrics metrics;                      // under the thesis's rule: a collision fails
  task::EvalMetrics metrics_collisions_not_fatal;  // the same episodes, a collision not ending them
  task::GoalSet goals = task::GoalSet::train;     // the goals its episodes drew (not with a file)
  std::string episodes_file_crc32;                // of the episodes file, when one was given
  std::vector<task::EpisodeRecord> outcomes, outcomes_collisions_not_fatal;
  std::filesystem::path output;
  // What was evaluated, as eval.json's "used" says: the agent and encoder checkpoints and the ids
  // of the runs that wrote them (empty for checkpoints from before run ids).
  std::filesystem::path agent, encoder;
  std::string agent_run, encoder_run;
};

EvalResult evaluate_run(const sim::SimConfig& sim, const task::TaskConfig& task, const RlConfig& rl,
                        const std::filesystem::path& run_dir, const EvalRequest& request);

}  // namespace hernav::rl
