#include "hernav/rl/agent_checkpoint.hpp"

#include "hernav/core/error.hpp"

namespace hernav::rl {

std::string network_description(const NetworkConfig& n) {
  return cat("latent ", n.latent, ", position ", n.position, ", goal ", n.goal, ", actions ", n.actions, ", lstm ",
             n.lstm_units, ", fc ", n.fc_units);
}

namespace {

void check_network(const nn::Checkpoint& c, const std::string& file, const NetworkConfig& network) {
  if (!c.has("agent.network")) fail(file, ": not an agent checkpoint");
  const std::string stored = c.get_text("agent.network"), wanted = network_description(network);
  if (stored != wanted) fail(file, ": made for another network (checkpoint: ", stored, "; config: ", wanted, ")");
}

void put_scaler(nn::Checkpoint& c, const LatentScaler& s) {
  c.put_array<float>("latents.mean", s.mean, {static_cast<std::int64_t>(s.mean.size())});
  c.put_array<float>("latents.std", s.stddev, {static_cast<std::int64_t>(s.stddev.size())});
}

void get_scaler(const nn::Checkpoint& c, LatentScaler& s) {
  const auto n = static_cast<std::size_t>(c.get("latents.mean").shape.at(0));
  s.mean.resize(n);
  s.stddev.resize(n);
  c.read_array<float>("latents.mean", s.mean);
  c.read_array<float>("latents.std", s.stddev);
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
  put_scaler(c, s.scaler);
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
  get_scaler(c, s.scaler);
  return static_cast<int>(c.get_int("episode"));
}

void load_agent_network(const nn::Checkpoint& c, const std::string& file, DrqnNetwork& online, LatentScaler& scaler) {
  check_network(c, file, online.config());
  nn::get_params(c, "online.", online.params());
  get_scaler(c, scaler);
}

}  // namespace hernav::rl
