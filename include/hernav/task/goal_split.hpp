// Held-out goals within a room (docs/experiments.md, "Three kinds of data"): the room's floor is
// cut into square blocks, and a seeded share of the blocks holds the validation goals. Training
// episodes draw their goals from the other blocks only, so a validation episode asks for a place
// the agent was never asked to reach. Blocks rather than single cells: with a success distance of
// two cells, a validation cell beside a training cell would be reached by going to the latter.
#pragma once
#include <vector>

#include "hernav/core/config_schema.hpp"
#include "hernav/sim/nav_grid.hpp"

namespace hernav::task {

// Which goals an episode may draw: train (the training blocks), validation (the held-out
// blocks), or any cell.
enum class GoalSet { train, validation, any };
constexpr auto enum_names(GoalSet) {
  return config::names<GoalSet>({{GoalSet::train, "train"}, {GoalSet::validation, "validation"}, {GoalSet::any, "any"}});
}

struct GoalSplitConfig {
  double validation = 0.2;  // share of the blocks that hold validation goals; 0: no split
  double block_m = 0.72;    // block side in metres (twice the default success distance)
  int seed = 1;             // which blocks; the same in every run of every seed
  // Training goals closer than this to a held-out goal are dropped (they are neither): with
  // success_distance + one cell (0.54 m at the defaults) no held-out goal is reached by going to
  // a training goal, so the split asks for new places rather than the edges of trained ones.
  double guard_m = 0;

  template <class V>
  void visit(V& v) {
    v.field("validation", validation, "share of each room's goal blocks held out as validation goals (0: none)",
            config::Range{0.0, 0.9});
    v.field("block_m", block_m, "side of the square blocks the goals are split by, in metres", config::Range{0.01, 100.0});
    v.field("seed", seed, "seed of the split (fixed across runs, so every run holds out the same goals)",
            config::Range{0, 1000000000});
    v.field("guard_m", guard_m,
            "drop training goals within this distance of a held-out goal (0: none; success_distance + a cell: "
            "no held-out goal is reached by going to a training goal)",
            config::Range{0.0, 100.0});
  }
};

struct GoalCells {
  std::vector<int> train;           // cells, ascending (without the guard band's)
  std::vector<int> validation;      // cells, ascending; empty without a split
  std::vector<int> all;             // every cell
  std::vector<char> is_validation;  // per cell
  int blocks = 0;                   // blocks with a reachable cell
  int held_out_blocks = 0;          // of which validation
  int guarded = 0;                  // cells of neither set: training cells within guard_m of a held-out one

  const std::vector<int>& of(GoalSet set) const;
};

// The split of one room's reachable cells. Blocks are counted on the room's grid; of the blocks
// with a reachable cell, round(validation x blocks) are held out (at least one when the share is
// positive and the room has two blocks or more), chosen by a shuffle seeded by `seed` and the
// room's block count. With guard_m > 0, training cells within guard_m of a validation cell are
// left out of `train` (they stay in `all`).
GoalCells split_goal_cells(const sim::NavGrid& grid, const GoalSplitConfig& config);

}  // namespace hernav::task
