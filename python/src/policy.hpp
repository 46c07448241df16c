// The trained pieces of a run folder, for Python: the frozen encoder (frames to codes) and the
// agent acting greedily, one LSTM state carried through an episode, on the same inputs the
// trainer built (code through the agent's latent transform, position, goal, previous action).
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hernav/ae/encoder.hpp"
#include "hernav/nn/tensor.hpp"
#include "hernav/pipeline/config.hpp"
#include "hernav/rl/drqn_network.hpp"
#include "hernav/rl/latent_transform.hpp"
#include "hernav/task/depth_strip.hpp"
#include "hernav/task/observation.hpp"
#include "hernav/task/way_map.hpp"

namespace hernav::python {

class Encoder {
 public:
  Encoder(const Encoder&) = delete;
  Encoder& operator=(const Encoder&) = delete;
  explicit Encoder(const std::filesystem::path& run_dir);
  // The same from the run's config, already read.
  Encoder(const pipeline::Config& config, const std::filesystem::path& run_dir);
  int latent_size() const { return encoder_->latent_size(); }
  // `count` RGB8 frames of width x height, one after another, into count x latent_size floats.
  void encode(const std::uint8_t* frames, int count, int width, int height, float* out);
  const std::string& run_id() const { return encoder_->run_id(); }

 private:
  std::unique_ptr<ae::FrozenEncoder> encoder_;
};

class Policy {
 public:
  Policy(const Policy&) = delete;
  Policy& operator=(const Policy&) = delete;
  // The run's agent_latest.ckpt, or `checkpoint` when given, and the encoder it was trained on.
  explicit Policy(const std::filesystem::path& run_dir, const std::filesystem::path& checkpoint = {});
  Policy(const pipeline::Config& config, const std::filesystem::path& run_dir, const std::filesystem::path& checkpoint);
  int action_count() const { return layout_.actions; }
  // The encoder's code size: what act() takes (the network may see fewer, rl.train.latent_components).
  int latent_size() const { return encoder_.latent_size(); }
  bool sees_position() const { return layout_.position; }
  // Whether it takes the goal in its own frame (rl.goal_frame: agent), which needs the heading.
  bool sees_heading() const { return layout_.goal_frame == task::GoalFrame::agent || layout_.visits > 0 || layout_.way > 0; }
  // Zeroes the LSTM state, the visit memory's path and the map's way; `previous_action` is the episode's first previous action.
  void begin_episode(int previous_action);
  // Whether it sees a depth strip (rl.depth_strip) or the map's way (rl.map_way), which need the depth image.
  bool sees_depth() const { return layout_.depth > 0 || layout_.way > 0; }
  // One greedy step from a raw (unstandardised) code: returns the action, keeps the Q-values.
  // `heading` is the grid's (0..3); only an agent that sees_heading() reads it. `depth` (width x
  // height metres) is read by an agent that sees_depth() only, and it needs one.
  int act(const float* latent, const Eigen::Vector2f& position, int heading, const Eigen::Vector2f& goal,
          const float* depth = nullptr, int width = 0, int height = 0);
  // The same from an RGB8 frame, encoded first; `depth` has the frame's size.
  int act_frame(const std::uint8_t* rgb, int width, int height, const Eigen::Vector2f& position, int heading,
                const Eigen::Vector2f& goal, const float* depth = nullptr);
  const std::vector<float>& q_values() const { return q_; }

 private:
  std::unique_ptr<rl::DrqnNetwork> network_;
  task::ObservationLayout layout_;
  task::DepthStripConfig depth_strip_;
  rl::LatentTransform latent_transform_;
  Encoder encoder_;
  nn::Tensor<float> x_, h_, c_;
  std::vector<float> code_, frame_code_, q_;  // the transformed input code and depth strip; a frame's raw code
  std::vector<Eigen::Vector2f> path_;  // the episode's positions so far (rl.visit_memory, rl.map_way)
  task::WayGeometry way_geometry_;
  task::WayMap way_map_;
  std::vector<std::uint16_t> closed_;  // the frame's closed moves
  int sim_actions_ = 3;                // actions from here on are STOP
  int previous_action_ = 0;
  int previous_heading_ = 0;
};

}  // namespace hernav::python
