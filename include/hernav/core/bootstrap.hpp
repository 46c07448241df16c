// Intervals for rates measured over rooms and seeds. Episodes in one room are alike (the room is
// easy or hard) and runs of one seed are alike (the agent is good or bad), so a binomial interval
// over all episodes is too narrow: the two-level bootstrap resamples rooms, then seeds, and takes
// the percentile interval of the resampled means (Davison & Hinkley 1997, §3.8; Field & Welsh
// 2007 for crossed designs). A paired comparison (two agents on the same episodes, seed k of one
// against seed k of the other) bootstraps the per-episode differences the same way.
#pragma once
#include <cstdint>
#include <vector>

#include "hernav/core/statistics.hpp"

namespace hernav {

// Episode outcomes (1 success, 0 failure, or any value to average) summed per (seed, room).
class ClusteredOutcomes {
 public:
  ClusteredOutcomes(int seeds, int rooms);
  void add(int seed, int room, double value);

  int seeds() const { return seeds_; }
  int rooms() const { return rooms_; }
  double sum(int seed, int room) const { return sum_[index(seed, room)]; }
  int count(int seed, int room) const { return count_[index(seed, room)]; }
  int episodes() const;
  double mean() const;  // over all episodes; NaN without any

  // a - b episode by episode, for two arms that played the same episodes with the same seeds: an
  // Error unless each (seed, room) holds as many episodes in both.
  static ClusteredOutcomes difference(const ClusteredOutcomes& a, const ClusteredOutcomes& b);

 private:
  std::size_t index(int seed, int room) const;
  int seeds_, rooms_;
  std::vector<double> sum_;
  std::vector<int> count_;
};

struct BootstrapEstimate {
  double estimate = NAN;  // the mean over all episodes
  Interval ci;            // percentile interval of the resampled means
  int replicates = 0;
};

// The two-level bootstrap of outcomes.mean(): each replicate draws the rooms with replacement,
// then the seeds with replacement, and averages the episodes of every drawn (seed, room) pair.
// With one seed it is the room (cluster) bootstrap. Deterministic in `seed`.
BootstrapEstimate two_level_bootstrap(const ClusteredOutcomes& outcomes, int replicates = 2000,
                                      std::uint64_t seed = 1, double level = 0.95);

}  // namespace hernav
