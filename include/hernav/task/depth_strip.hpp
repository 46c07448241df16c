// A low-resolution depth sensor (rl.depth_strip): the camera's depth image pooled into a few
// blocks, each the nearest depth it holds, clipped and scaled to [0, 1]. The frozen image code
// does not tell the agent what is in front of it in a room it never saw (experiments/
// generalisation/); this says how far the nearest surface is in each part of the view.
#pragma once
#include "hernav/core/config_schema.hpp"

namespace hernav::task {

struct DepthStripConfig {
  int columns = 0;     // blocks across the image; 0: no depth strip
  int rows = 1;        // blocks down the image
  double max_m = 2.0;  // depths are clipped here, then divided by it

  bool on() const { return columns > 0; }
  int size() const { return on() ? columns * rows : 0; }

  template <class V>
  void visit(V& v) {
    v.field("columns", columns,
            "depth blocks across the view given to the agent, each the nearest depth it holds (0: none); turns on "
            "sim.camera.depth",
            config::Range{0, 256});
    v.field("rows", rows, "depth blocks down the view", config::Range{1, 256});
    v.field("max_m", max_m, "depths are clipped at this many metres, then scaled to [0, 1]", config::Range{0.01, 100.0});
  }
};

// Pools one depth image (width x height metres, top row first) into config.size() floats, row by
// row of blocks: the minimum of each block, min(d, max_m) / max_m. Blocks split the image as
// evenly as integer bounds allow; an Error when it has fewer pixels than blocks.
void pool_depth_strip(const float* depth, int width, int height, const DepthStripConfig& config, float* out);

}  // namespace hernav::task
