// agent_latest.ckpt: everything a training run needs to continue exactly where it stopped.
#pragma once
#include <string>

#include "hernav/core/rng.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "hernav/rl/drqn_network.hpp"
#include "hernav/rl/epsilon.hpp"
#include "hernav/rl/latent_transform.hpp"
#include "hernav/rl/replay.hpp"
#include "hernav/rl/rl_config.hpp"
#include "hernav/rl/training_log.hpp"

namespace hernav::rl {

struct AgentState {
  DoubleQLearner& learner;
  SequenceReplay& replay;
  EpsilonSchedule& epsilon;
  Rng& rng;
  TrainingLog& log;
  LatentTransform& latent_transform;
};

void save_agent_state(nn::Checkpoint& c, const NetworkConfig& network, AgentInputs inputs, int episode,
                      const AgentState& state);
// Restores the state; returns the episode to continue from. An Error naming `file` when the
// checkpoint was made for another network.
int load_agent_state(const nn::Checkpoint& c, const std::string& file, const NetworkConfig& network, AgentState& state);

// Only the online network and the latent transform (evaluation). An Error naming `file` when the
// transform does not give the network's input size.
void load_agent_network(const nn::Checkpoint& c, const std::string& file, DrqnNetwork& online,
                        LatentTransform& latent_transform);

// The latent transform alone (what the agent does to a code before its network sees it), for a
// peer given the agent's own inputs (python: agent_codes).
LatentTransform read_latent_transform(const nn::Checkpoint& c, const std::string& file);

std::string network_description(const NetworkConfig& network);

}  // namespace hernav::rl
