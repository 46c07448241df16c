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

ModelConfig get_architecture(const nn::Checkpoint& c, const std::string& file) {
  if (!c.has("ae.architecture")) fail(file, ": not an autoencoder checkpoint");
  return config::from_yaml<ModelConfig>(c.get_text("ae.architecture"), file + ": ae.architecture");
}

Normalizer get_model(const nn::Checkpoint& c, const std::string& file, Autoencoder<float>& model) {
  const std::string differs =
      config::first_difference(config::to_yaml(get_architecture(c, file)), config::to_yaml(model.config()));
  if (!differs.empty())
    fail(file, ": made for a different autoencoder architecture (", differs, "; the checkpoint's value first)");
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
  c.put_array<double>("history.validation_psnr", h.validation_psnr, {n});
  c.put_array<double>("history.test_psnr", h.test_psnr, {n});
}

LossHistory get_history(const nn::Checkpoint& c) {
  LossHistory h;
  const auto n = static_cast<std::size_t>(c.get("history.iteration").shape.at(0));
  h.iteration.resize(n);
  h.train.resize(n);
  h.validation.assign(n, NAN);
  h.test.assign(n, NAN);
  h.validation_psnr.assign(n, NAN);
  h.test_psnr.assign(n, NAN);
  c.read_array<std::int64_t>("history.iteration", h.iteration);
  c.read_array<double>("history.train", h.train);
  if (c.has("history.validation")) {
    c.read_array<double>("history.validation", h.validation);
    c.read_array<double>("history.test", h.test);
  } else {
    c.read_array<double>("history.val", h.test);  // before held-out frames, "val" was the test rooms
  }
  if (c.has("history.test_psnr")) {  // a checkpoint from before them has none
    c.read_array<double>("history.validation_psnr", h.validation_psnr);
    c.read_array<double>("history.test_psnr", h.test_psnr);
  }
  return h;
}

}  // namespace hernav::ae
