// The agent's training record: one row per episode (train.csv) and one per evaluation
// (eval.csv), kept in the checkpoint so a resumed run continues the same files.
#pragma once
#include <filesystem>
#include <vector>

#include "hernav/nn/checkpoint.hpp"
#include "hernav/task/episode.hpp"
#include "hernav/task/measures.hpp"

namespace hernav::rl {

struct TrainingLog {
  std::vector<std::int32_t> episode, steps, success, collision;
  std::vector<double> episode_return, epsilon, loss;
  std::vector<std::int32_t> eval_episode;
  std::vector<double> eval_success, eval_collision, eval_timeout, eval_spl, eval_f1, eval_steps;

  void add_episode(int number, const task::EpisodeRecord& outcome, double eps, double mean_loss);
  void add_eval(int number, const task::EvalMetrics& m);
  void write_csv(const std::filesystem::path& run_dir) const;
  void save(nn::Checkpoint& c) const;
  void load(const nn::Checkpoint& c);
};

}  // namespace hernav::rl
