// The `rl:` section of a config: the agent's inputs, network, update, replay, HER, rewards,
// exploration, training loop and evaluation.
#pragma once
#include <string>

#include "hernav/rl/drqn_network.hpp"
#include "hernav/rl/epsilon.hpp"
#include "hernav/rl/her.hpp"
#include "hernav/rl/replay.hpp"
#include "hernav/rl/reward.hpp"
#include "hernav/rl/train_config.hpp"

namespace hernav::rl {

struct RlConfig {
  std::string inputs = "images_and_positions";  // table A.2: latent + position, or latent only
  NetworkConfig network;
  UpdateConfig update;
  ReplayConfig replay;
  HerConfig her;
  RewardConfig reward;
  EpsilonConfig epsilon;
  TrainLoopConfig train;
  EvalConfig eval;

  bool positions() const { return inputs == "images_and_positions"; }

  template <class V>
  void visit(V& v) {
    v.field("inputs", inputs, "what the LSTM sees besides goal and previous action: images_and_positions or images_only",
            config::OneOf{"images_and_positions", "images_only"});
    v.section("network", network);
    v.section("update", update);
    v.section("replay", replay);
    v.section("her", her);
    v.section("reward", reward);
    v.section("epsilon", epsilon);
    v.section("train", train);
    v.section("eval", eval);
  }
};

}  // namespace hernav::rl
