// What the MPI ranks share of a training round: every rank's episodes for the common log and ε,
// and the greedy evaluation split across the ranks and gathered back (with one process: nothing
// to share, the results are returned as they are).
#pragma once
#include <cstdint>
#include <vector>

#include "hernav/rl/agent.hpp"
#include "hernav/rl/evaluation.hpp"

namespace hernav::rl {

// Every rank's episodes of a round, in rank order (with one rank: `mine` itself). Only what the
// training log, ε and the progress need is carried: steps, success, collision, time-out, return.
std::vector<task::EpisodeRecord> gather_episodes(const std::vector<task::EpisodeRecord>& mine);

// Greedy evaluation, its episodes split across the ranks and gathered back in their order, so
// every rank gets the metrics one process would have computed.
task::EvalMetrics evaluate_split(task::NavTask& task, Agent& actor, int episodes, std::uint64_t seed,
                                 task::GoalSet goals);

}  // namespace hernav::rl
