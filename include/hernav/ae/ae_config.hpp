// The `ae:` section of a config: the autoencoder's sizes and its training loop.
#pragma once
#include "hernav/ae/model_config.hpp"
#include "hernav/ae/train_config.hpp"

namespace hernav::ae {

struct AeConfig {
  ModelConfig model;
  TrainConfig train;

  template <class V>
  void visit(V& v) {
    v.section("model", model);
    v.section("train", train);
  }
};

}  // namespace hernav::ae
