#include "hernav/ae/ae_checkpoint.hpp"

#include <cmath>

#include "hernav/core/config_schema.hpp"
#include "hernav/core/error.hpp"

namespace hernav::ae {

void put_model(nn::Checkpoint& c, const Autoencoder<float>& model, const Normalizer& normalizer) {
  c.put_text("ae.architecture", config::to_yaml(model.config()));
  nn::put_params(c, "ae.", model.params());
  c.put_array<float>("ae.norm.mean", normalizer.mean(), {3});
  c.put_array<float>("ae.norm.std", normalizer.stddev(), {3});
}

Normalizer get_model(const nn::Checkpoint& c, const std::string& file, Autoencoder<float>& model) {
  if (!c.has("ae.architecture")) fail(file, ": not an autoencoder checkpoint");
  const std::string stored = c.get_text("ae.architecture");
  const std::string wanted = config::to_yaml(model.config());
  if (stored != wanted) {
    // Name the first key that differs: the usual cause is a changed ae.model in the config.
    std::string a = stored, b = wanted, differs;
    for (std::size_t i = 0, j = 0; i < a.size() && j < b.size();) {
      const auto ea = a.find('\n', i), eb = b.find('\n', j);
      const std::string la = a.substr(i, ea - i), lb = b.substr(j, eb - j);
      if (la != lb) {
        differs = "checkpoint has '" + la.substr(0, la.find('#')) + "', config has '" + lb.substr(0, lb.find('#')) + "'";
        break;
      }
      if (ea == std::string::npos || eb == std::string::npos) break;
      i = ea + 1, j = eb + 1;
    }
    fail(file, ": made for a different autoencoder architecture (", differs, ")");
  }
  nn::get_params(c, "ae.", model.params());
  std::array<float, 3> mean{}, stddev{};
  c.read_array<float>("ae.norm.mean", mean);
  c.read_array<float>("ae.norm.std", stddev);
  return Normalizer(mean, stddev);
}

void put_history(nn::Checkpoint& c, const LossHistory& h) {
  const auto n = static_cast<std::int64_t>(h.iteration.size());
  c.put_array<std::int64_t>("history.iteration", h.iteration, {n});
  c.put_array<double>("history.train", h.train, {n});
  c.put_array<double>("history.validation", h.validation, {n});
  c.put_array<double>("history.test", h.test, {n});
}

LossHistory get_history(const nn::Checkpoint& c) {
  LossHistory h;
  const auto n = static_cast<std::size_t>(c.get("history.iteration").shape.at(0));
  h.iteration.resize(n);
  h.train.resize(n);
  h.validation.assign(n, NAN);
  h.test.assign(n, NAN);
  c.read_array<std::int64_t>("history.iteration", h.iteration);
  c.read_array<double>("history.train", h.train);
  if (c.has("history.validation")) {
    c.read_array<double>("history.validation", h.validation);
    c.read_array<double>("history.test", h.test);
  } else {
    c.read_array<double>("history.val", h.test);  // before held-out frames, "val" was the test rooms
  }
  return h;
}

}  // namespace hernav::ae
