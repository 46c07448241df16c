// The `rl:` section of a config. The network and its update now; replay and training keys join it later.
#pragma once
#include "hernav/rl/drqn_network.hpp"

namespace hernav::rl {

struct RlConfig {
  NetworkConfig network;
  UpdateConfig update;

  template <class V>
  void visit(V& v) {
    v.section("network", network);
    v.section("update", update);
  }
};

}  // namespace hernav::rl
