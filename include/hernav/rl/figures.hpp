// The agent's figures (thesis figs 4.7-4.8, 4.22-4.23, 4.27-4.30): learning curves, loss,
// steps per evaluation episode, trajectories on the top-down map, and action usage.
#pragma once
#include <filesystem>
#include <vector>

#include "hernav/rl/agent.hpp"
#include "hernav/rl/training_log.hpp"
#include "hernav/sim/scene_world.hpp"
#include "hernav/task/measures.hpp"

namespace hernav::rl {

// learning_curves.png (success / failure rate over the last 100 episodes, their ratio, F1, and
// greedy evaluations) and loss.png.
void plot_training(const TrainingLog& log, const std::filesystem::path& folder);

// steps.png (bars coloured by outcome), actions.png (how often each action was taken) and
// trajectories.png (the first episodes drawn on the maps of up to four of the scenes evaluated,
// side by side, start and goal marked; about `trajectories` episodes in all, at least 3 per scene).
// `stop_action`: STOP's index (task.stop_action), or -1.
void plot_evaluation(const std::vector<task::EpisodeRecord>& outcomes, const task::EvalMetrics& metrics,
                     const std::vector<std::shared_ptr<const sim::SceneWorld>>& worlds, double agent_height,
                     const std::filesystem::path& folder, int stop_action = -1, int trajectories = 12);

}  // namespace hernav::rl
