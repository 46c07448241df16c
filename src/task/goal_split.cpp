#include "hernav/task/goal_split.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "hernav/core/rng.hpp"

namespace hernav::task {
namespace {

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

}  // namespace

const std::vector<int>& GoalCells::of(GoalSet set) const {
  switch (set) {
    case GoalSet::train: return train;
    case GoalSet::validation: return validation;
    case GoalSet::any: break;
  }
  return all;
}

GoalCells split_goal_cells(const sim::NavGrid& grid, const GoalSplitConfig& config) {
  GoalCells cells;
  const int n = grid.cell_count();
  cells.is_validation.assign(static_cast<std::size_t>(n), 0);
  const int side = std::max(1, static_cast<int>(std::lround(config.block_m / grid.grid_size())));
  // Blocks in a fixed order (by their grid coordinates), each with its cells.
  std::map<std::pair<int, int>, std::vector<int>> blocks;
  for (int c = 0; c < n; ++c) {
    const Eigen::Vector2i g = grid.grid_coordinates(c);
    blocks[{floor_div(g.x(), side), floor_div(g.y(), side)}].push_back(c);
  }
  int held = 0;
  if (config.validation > 0 && blocks.size() >= 2)
    held = std::max(1, static_cast<int>(std::lround(config.validation * double(blocks.size()))));
  held = std::min(held, static_cast<int>(blocks.size()) - 1);  // training keeps at least one block
  cells.blocks = static_cast<int>(blocks.size());
  cells.held_out_blocks = std::max(held, 0);
  std::vector<const std::vector<int>*> order;
  for (const auto& [key, members] : blocks) order.push_back(&members);
  Rng rng(Rng::stream_seed(static_cast<std::uint64_t>(config.seed), order.size()));
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);  // Fisher-Yates
  for (int b = 0; b < held; ++b)
    for (const int c : *order[static_cast<std::size_t>(b)]) cells.is_validation[static_cast<std::size_t>(c)] = 1;
  for (int c = 0; c < n; ++c) {
    if (cells.is_validation[static_cast<std::size_t>(c)]) cells.validation.push_back(c);
    cells.all.push_back(c);
  }
  const auto guarded = [&](int c) {  // a training cell too near a held-out one
    if (config.guard_m <= 0) return false;
    for (const int v : cells.validation)
      if ((grid.position(c) - grid.position(v)).norm() <= config.guard_m + 1e-9) return true;
    return false;
  };
  for (int c = 0; c < n; ++c) {
    if (cells.is_validation[static_cast<std::size_t>(c)]) continue;
    if (guarded(c)) ++cells.guarded;
    else cells.train.push_back(c);
  }
  return cells;
}

}  // namespace hernav::task
