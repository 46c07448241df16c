// N task environments stepped together in one call (Gymnasium's vector API, autoreset on the
// step after an episode ends), writing straight into the caller's arrays. They share one Task:
// the scenes, the renderer with its pose cache, and the codes.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "task.hpp"

namespace hernav::python {

// Where a batch step writes; null members are not written. Row i of each belongs to env i.
struct BatchOutput {
  std::uint8_t* rgb = nullptr;   // N x H x W x 3
  float* depth = nullptr;        // N x H x W
  float* latent = nullptr;       // N x latent
  double* position = nullptr;    // N x 2
  double* goal = nullptr;        // N x 2
  std::int64_t* previous_action = nullptr;
  double* reward = nullptr;
  bool* terminated = nullptr;
  bool* truncated = nullptr;
  bool* success = nullptr;
  bool* collision = nullptr;
  double* distance = nullptr;
  double* shortest_path_m = nullptr;
  bool* reset = nullptr;  // the row began a new episode in this call (autoreset)
};

class BatchEnv {
 public:
  BatchEnv(const BatchEnv&) = delete;
  BatchEnv& operator=(const BatchEnv&) = delete;
  BatchEnv(std::shared_ptr<Task> task, int count);
  int count() const { return static_cast<int>(envs_.size()); }
  // Every env starts an episode; env i is seeded with seed + i when a seed is given.
  void reset(std::optional<std::uint64_t> seed, const BatchOutput& out);
  // Env i steps with actions[i], or starts a new episode if its last one ended (its action unused).
  void step(const std::int64_t* actions, const BatchOutput& out);
  TaskEnv& env(int i) { return *envs_[static_cast<std::size_t>(i)]; }

 private:
  void write_observation(int i, const BatchOutput& out);  // all but the frames
  void write_frames(const BatchOutput& out);
  std::shared_ptr<Task> task_;
  std::vector<std::unique_ptr<TaskEnv>> envs_;
};

}  // namespace hernav::python
