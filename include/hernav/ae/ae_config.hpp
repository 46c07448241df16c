// The `ae:` section of a config. The model's sizes now; dataset and training keys join it later.
#pragma once
#include "hernav/ae/model_config.hpp"

namespace hernav::ae {

struct AeConfig {
  ModelConfig model;

  template <class V>
  void visit(V& v) {
    v.section("model", model);
  }
};

}  // namespace hernav::ae
