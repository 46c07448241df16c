#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <unistd.h>
#include <vector>

#include "hernav/ae/ae_checkpoint.hpp"
#include "hernav/ae/encoder.hpp"
#include "hernav/core/rng.hpp"

namespace hernav::ae {
namespace {

// Not the default preset's architecture, and not ModelConfig's defaults either: the encoder can
// only get it from the checkpoint.
ModelConfig unusual() {
  ModelConfig c;
  c.resolution = 32;
  c.latent = 24;
  c.linear_path = true;
  c.bottleneck_channels = 4;
  c.encoder_widths = {4, 4, 8, 8, 8, 8};
  c.decoder_widths = {8, 8, 8, 4, 4, 3};
  return c;
}

TEST(FrozenEncoder, TakesTheArchitectureItsCheckpointHolds) {
  const auto file = std::filesystem::temp_directory_path() / ("hernav_frozen_" + std::to_string(::getpid()) + ".ckpt");
  Autoencoder<float> model(unusual(), 5);
  const Normalizer normalizer({0.4f, 0.5f, 0.6f}, {0.2f, 0.25f, 0.3f});
  nn::Checkpoint c;
  put_model(c, model, normalizer);
  c.save(file);

  FrozenEncoder encoder(file);
  EXPECT_EQ(encoder.latent_size(), 24);
  // The same codes as the model it was saved from, through the same normaliser.
  std::vector<std::uint8_t> frame(32 * 32 * 3);
  Rng rng(2);
  for (auto& byte : frame) byte = static_cast<std::uint8_t>(rng.below(256));
  std::vector<float> code(24);
  encoder.encode({frame.data()}, 32, 32, code.data());
  nn::Tensor<float> x;
  normalizer.to_input({frame.data()}, 32, 32, 32, x);
  const nn::Tensor<float>& expected = model.encode(x);
  for (std::size_t i = 0; i < code.size(); ++i) EXPECT_EQ(code[i], expected[i]) << i;
  std::filesystem::remove(file);
}

TEST(FrozenEncoder, KeysTheCheckpointPredatesTakeTheirDefaults) {
  ModelConfig plain = unusual();
  plain.linear_path = false;
  nn::Checkpoint c;
  put_model(c, Autoencoder<float>(plain, 1), Normalizer());
  const std::string text = c.get_text("ae.architecture");
  const std::string before_key = std::regex_replace(text, std::regex("linear_path: false[^\\n]*\\n"), "");
  ASSERT_NE(before_key, text) << text;
  c.put_text("ae.architecture", before_key);
  const ModelConfig read = get_architecture(c, "old.ckpt");
  EXPECT_FALSE(read.linear_path);
  EXPECT_EQ(read.latent, 24);
  EXPECT_EQ(read.encoder_widths, plain.encoder_widths);
  // A damaged text is one clear error naming the file.
  c.put_text("ae.architecture", "latent: [1, 2\n");
  try {
    get_architecture(c, "bad.ckpt");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.ckpt: ae.architecture"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hernav::ae
