#include "hernav/rl/agent_checkpoint.hpp"

#include "hernav/core/error.hpp"

namespace hernav::rl {

std::string network_description(const NetworkConfig& n) {
  // The depth strip, the visit memory and the way are named only when there, so older checkpoints keep their description.
  return cat("latent ", n.latent, n.image ? "" : " (blind)", n.depth > 0 ? cat(", depth strip ", n.depth) : std::string(),
             n.visits > 0 ? cat(", visits ", n.visits) : std::string(), n.way > 0 ? cat(", way ", n.way) : std::string(),
             ", position ", n.position, ", goal ", n.goal, ", actions ",
             n.actions, ", lstm ", n.lstm_units, ", fc ", n.fc_units);
}

namespace {

void check_network(const nn::Checkpoint& c, const std::string& file, const NetworkConfig& network) {
  if (!c.has("agent.network")) fail(file, ": not an agent checkpoint");
  const std::string stored = c.get_text("agent.network"), wanted = network_description(network);
  if (stored != wanted) fail(file, ": made for another network (checkpoint: ", stored, "; config: ", wanted, ")");
}

void put_transform(nn::Checkpoint& c, const LatentTransform& t) {
  c.put_array<float>("latents.mean", t.mean, {static_cast<std::int64_t>(t.mean.size())});
  c.put_array<float>("latents.std", t.stddev, {static_cast<std::int64_t>(t.stddev.size())});
  if (!t.projects()) return;
  // Row-major, one principal axis per row.
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = t.components;
  c.put_array<float>("latents.components", std::span<const float>(rows.data(), static_cast<std::size_t>(rows.size())),
                     {static_cast<std::int64_t>(rows.rows()), static_cast<std::int64_t>(rows.cols())});
}

// Checkpoints from before rl.train.latent_components have no components: no projection.
LatentTransform read_transform(const nn::Checkpoint& c, const std::string& file) {
  LatentTransform t;
  const auto n = static_cast<std::size_t>(c.get("latents.mean").shape.at(0));
  t.mean.resize(n);
  t.stddev.resize(n);
  c.read_array<float>("latents.mean", t.mean);
  c.read_array<float>("latents.std", t.stddev);
  t.components.resize(0, static_cast<Eigen::Index>(n));
  if (c.has("latents.components")) {
    const std::vector<std::int64_t> shape = c.get("latents.components").shape;
    if (shape.size() != 2 || shape[1] != static_cast<std::int64_t>(n))
      fail(file, ": latents.components does not fit codes of ", n, " numbers");
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows(shape[0], shape[1]);
    c.read_array<float>("latents.components", std::span<float>(rows.data(), static_cast<std::size_t>(rows.size())));
    t.components = rows;
  }
  return t;
}

void get_transform(const nn::Checkpoint& c, const std::string& file, int network_latent, LatentTransform& t) {
  t = read_transform(c, file);
  const int n = static_cast<int>(t.mean.size());
  if (!t.empty() && t.out_dim(n) != network_latent)
    fail(file, ": its latent transform gives ", t.out_dim(n), " numbers, the network takes ",
         network_latent, " (rl.train.latent_components)");
}

}  // namespace

void save_agent_state(nn::Checkpoint& c, const NetworkConfig& network, AgentInputs inputs, int episode,
                      const AgentState& s) {
  c.put_text("agent.network", network_description(network));
  c.put_text("agent.inputs", config::name_of(inputs));
  c.put_int("episode", episode);
  nn::put_params(c, "online.", s.learner.online().params());
  nn::put_params(c, "target.", s.learner.target().params());
  nn::put_adam(c, "adam.", s.learner.optimizer());
  c.put_int("learner.updates", s.learner.updates());
  const double epsilon = s.epsilon.value();  // binary: text would round it
  c.put_array<double>("epsilon", std::span<const double>(&epsilon, 1), {1});
  c.put_text("rng", s.rng.save_state());
  s.replay.save(c, "replay.");
  s.log.save(c);
  put_transform(c, s.latent_transform);
}

int load_agent_state(const nn::Checkpoint& c, const std::string& file, const NetworkConfig& network, AgentState& s) {
  check_network(c, file, network);
  nn::get_params(c, "online.", s.learner.online().params());
  nn::get_params(c, "target.", s.learner.target().params());
  nn::get_adam(c, "adam.", s.learner.optimizer());
  s.learner.set_updates(c.get_int("learner.updates"));
  double epsilon = 0;
  c.read_array<double>("epsilon", std::span<double>(&epsilon, 1));
  s.epsilon.set(epsilon);
  s.rng.load_state(c.get_text("rng"));
  s.replay.load(c, "replay.");
  s.log.load(c);
  get_transform(c, file, network.latent, s.latent_transform);
  return static_cast<int>(c.get_int("episode"));
}

void load_agent_network(const nn::Checkpoint& c, const std::string& file, DrqnNetwork& online,
                        LatentTransform& latent_transform) {
  check_network(c, file, online.config());
  nn::get_params(c, "online.", online.params());
  get_transform(c, file, online.config().latent, latent_transform);
}

LatentTransform read_latent_transform(const nn::Checkpoint& c, const std::string& file) {
  if (!c.has("agent.network")) fail(file, ": not an agent checkpoint");
  return read_transform(c, file);
}

}  // namespace hernav::rl
