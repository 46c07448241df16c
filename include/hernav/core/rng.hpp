// Seeded random numbers. One engine type everywhere so that a seed reproduces a run, and its
// state can be saved in checkpoints as text.
#pragma once
#include <cstdint>
#include <random>
#include <string>

namespace hernav {

// splitmix64's finaliser of x + the golden ratio: well-spread seeds from neighbouring numbers.
std::uint64_t splitmix64(std::uint64_t x);

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1) : engine_(seed) {}

  // Uniform integer in [0, n).
  std::uint64_t below(std::uint64_t n) { return std::uniform_int_distribution<std::uint64_t>(0, n - 1)(engine_); }
  // Uniform real in [0, 1).
  double uniform() { return std::uniform_real_distribution<double>(0.0, 1.0)(engine_); }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  double normal(double mean = 0.0, double stddev = 1.0) {
    return std::normal_distribution<double>(mean, stddev)(engine_);
  }
  bool chance(double p) { return uniform() < p; }

  // A fresh seed drawn from this stream, for a child stream that must not overlap it.
  std::uint64_t split() { return engine_(); }

  // The seed of the index-th stream of a family named by `seed`, so that member of the family
  // can be drawn without drawing the others.
  static std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t index);

  std::mt19937_64& engine() { return engine_; }

  std::string save_state() const;
  void load_state(const std::string& state);

 private:
  std::mt19937_64 engine_;
};

}  // namespace hernav
