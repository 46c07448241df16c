#include "hernav/core/bootstrap.hpp"

#include <algorithm>
#include <cmath>

#include "hernav/core/error.hpp"
#include "hernav/core/rng.hpp"

namespace hernav {

ClusteredOutcomes::ClusteredOutcomes(int seeds, int rooms) : seeds_(seeds), rooms_(rooms) {
  if (seeds < 1 || rooms < 1) fail("bootstrap: ", seeds, " seeds and ", rooms, " rooms (at least one of each)");
  sum_.assign(static_cast<std::size_t>(seeds) * static_cast<std::size_t>(rooms), 0.0);
  count_.assign(sum_.size(), 0);
}

std::size_t ClusteredOutcomes::index(int seed, int room) const {
  if (seed < 0 || seed >= seeds_ || room < 0 || room >= rooms_)
    fail("bootstrap: seed ", seed, ", room ", room, " outside ", seeds_, " seeds x ", rooms_, " rooms");
  return static_cast<std::size_t>(seed) * static_cast<std::size_t>(rooms_) + static_cast<std::size_t>(room);
}

void ClusteredOutcomes::add(int seed, int room, double value) {
  const std::size_t i = index(seed, room);
  sum_[i] += value;
  ++count_[i];
}

int ClusteredOutcomes::episodes() const {
  int n = 0;
  for (const int c : count_) n += c;
  return n;
}

double ClusteredOutcomes::mean() const {
  double s = 0;
  for (const double v : sum_) s += v;
  const int n = episodes();
  return n > 0 ? s / n : NAN;
}

ClusteredOutcomes ClusteredOutcomes::difference(const ClusteredOutcomes& a, const ClusteredOutcomes& b) {
  if (a.seeds_ != b.seeds_ || a.rooms_ != b.rooms_)
    fail("bootstrap: a paired difference of ", a.seeds_, " x ", a.rooms_, " and ", b.seeds_, " x ", b.rooms_,
         " (seeds x rooms): the arms must share seeds and rooms");
  ClusteredOutcomes d(a.seeds_, a.rooms_);
  for (std::size_t i = 0; i < a.sum_.size(); ++i) {
    if (a.count_[i] != b.count_[i])
      fail("bootstrap: a paired difference needs the same episodes in both arms; seed ", i / a.rooms_, ", room ",
           i % a.rooms_, " has ", a.count_[i], " and ", b.count_[i]);
    d.sum_[i] = a.sum_[i] - b.sum_[i];
    d.count_[i] = a.count_[i];
  }
  return d;
}

BootstrapEstimate two_level_bootstrap(const ClusteredOutcomes& outcomes, int replicates, std::uint64_t seed,
                                      double level) {
  if (replicates < 10) fail("bootstrap: ", replicates, " replicates (at least 10)");
  if (!(level > 0 && level < 1)) fail("bootstrap: level ", level, " (between 0 and 1)");
  BootstrapEstimate out;
  out.estimate = outcomes.mean();
  out.replicates = replicates;
  if (outcomes.episodes() == 0) return out;
  Rng rng(seed);
  const int rooms = outcomes.rooms(), seeds = outcomes.seeds();
  std::vector<int> room_draw(static_cast<std::size_t>(rooms)), seed_draw(static_cast<std::size_t>(seeds));
  std::vector<double> means;
  means.reserve(static_cast<std::size_t>(replicates));
  for (long long draws = 0; static_cast<int>(means.size()) < replicates; ++draws) {
    if (draws > 1000LL * replicates) fail("bootstrap: nearly every resample drew only rooms without episodes");
    for (auto& r : room_draw) r = static_cast<int>(rng.below(static_cast<std::uint64_t>(rooms)));
    for (auto& s : seed_draw) s = static_cast<int>(rng.below(static_cast<std::uint64_t>(seeds)));
    double sum = 0;
    long long count = 0;
    for (const int s : seed_draw)
      for (const int r : room_draw) {
        sum += outcomes.sum(s, r);
        count += outcomes.count(s, r);
      }
    if (count > 0) means.push_back(sum / double(count));  // a draw of empty rooms only is drawn again
  }
  std::sort(means.begin(), means.end());
  const auto at = [&](double q) {  // the q-quantile by linear interpolation between order statistics
    const double x = q * double(means.size() - 1);
    const std::size_t i = static_cast<std::size_t>(std::floor(x));
    const double f = x - double(i);
    return i + 1 < means.size() ? means[i] * (1 - f) + means[i + 1] * f : means[i];
  };
  out.ci = {at((1 - level) / 2), at((1 + level) / 2)};
  return out;
}

}  // namespace hernav
