// The codes kept on disk: a second encoding of the same rooms reads them, bit for bit; a damaged
// file is encoded again; another encoder or camera is another file.
#include <gtest/gtest.h>

#include <fstream>

#include "hernav/ae/ae_checkpoint.hpp"
#include "hernav/ae/encoder.hpp"
#include "hernav/rl/latent_cache.hpp"
#include "rl_test_support.hpp"

namespace hernav {
namespace {

std::vector<float> all_codes(const task::LatentTable& t) {
  std::vector<float> v;
  for (int s = 0; s < t.scenes(); ++s) v.insert(v.end(), t.code(s, 0), t.code(s, 0) + std::size_t(t.poses(s)) * t.dim());
  return v;
}

std::vector<std::filesystem::path> cache_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& f : std::filesystem::directory_iterator(dir)) files.push_back(f.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(LatentCache, ASecondEncodingReadsTheSameCodesAndADamagedFileIsEncodedAgain) {
  test::TinyAgentSetup s("latent_cache");
  const auto cache = s.run_dir / "cache";
  sim::Env env(s.sim);
  ae::FrozenEncoder encoder(RunFiles(s.run_dir).ae_best());
  task::LatentTable plain(encoder.latent_size()), first(encoder.latent_size()), second(encoder.latent_size());
  rl::encode_all_poses(env, encoder, plain);
  rl::encode_all_poses(env, encoder, first, cache);
  ASSERT_EQ(cache_files(cache).size(), 1u);
  const auto file = cache_files(cache).front();
  const auto written = std::filesystem::last_write_time(file);
  rl::encode_all_poses(env, encoder, second, cache);
  EXPECT_EQ(all_codes(first), all_codes(plain));
  EXPECT_EQ(all_codes(second), all_codes(plain));
  EXPECT_EQ(std::filesystem::last_write_time(file), written) << "read, not written again";
  // Cut short (a run killed while writing leaves no such file, but a disk can): encoded again.
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  task::LatentTable third(encoder.latent_size());
  rl::encode_all_poses(env, encoder, third, cache);
  EXPECT_EQ(all_codes(third), all_codes(plain));
  EXPECT_EQ(cache_files(cache).size(), 1u);
  // Another encoder (other weights) and another camera each key a file of their own.
  ae::Autoencoder<float> other(s.ae_model, 4);
  nn::Checkpoint c;
  ae::put_model(c, other, ae::Normalizer());
  c.save(s.run_dir / "other.ckpt");
  ae::FrozenEncoder other_encoder(s.run_dir / "other.ckpt");
  task::LatentTable fourth(other_encoder.latent_size());
  rl::encode_all_poses(env, other_encoder, fourth, cache);
  EXPECT_NE(all_codes(fourth), all_codes(plain));
  EXPECT_EQ(cache_files(cache).size(), 2u);
  auto wider = s.sim;
  wider.camera.fov_deg += 10;
  sim::Env wide_env(wider);
  task::LatentTable fifth(encoder.latent_size());
  rl::encode_all_poses(wide_env, encoder, fifth, cache);
  EXPECT_EQ(cache_files(cache).size(), 3u);
}

TEST(LatentCache, DepthStripsMatchTheRenderedDepthAndAreReadBackFromTheirOwnFile) {
  test::TinyAgentSetup s("strip_cache");
  const auto cache = s.run_dir / "cache";
  auto sim = s.sim;
  sim.camera.depth = true;
  sim::Env env(sim);
  task::DepthStripConfig strip;
  strip.columns = 4;
  strip.rows = 2;
  task::LatentTable first(strip.size()), second(strip.size());
  rl::strip_all_poses(env, strip, first, cache);
  ASSERT_EQ(cache_files(cache).size(), 1u);
  rl::strip_all_poses(env, strip, second, cache);
  EXPECT_EQ(all_codes(second), all_codes(first));
  // Pose by pose, the strip is the pooled depth image of that pose's frame.
  std::vector<float> expected(static_cast<std::size_t>(strip.size()));
  float nearest = 1.0f, farthest = 0.0f;
  for (int pose = 0; pose < first.poses(0); pose += 7) {
    const sim::FrameView f = env.frames(0).frame(pose);
    task::pool_depth_strip(f.depth, f.width, f.height, strip, expected.data());
    EXPECT_EQ(std::vector<float>(first.code(0, pose), first.code(0, pose) + strip.size()), expected) << pose;
    for (float v : expected) {
      nearest = std::min(nearest, v);
      farthest = std::max(farthest, v);
    }
  }
  EXPECT_LT(nearest, farthest) << "some poses face nearer surfaces than others";
  // A camera without depth is refused; the image codes' key ignores camera.depth.
  sim::Env flat(s.sim);
  task::LatentTable third(strip.size());
  EXPECT_THROW(rl::strip_all_poses(flat, strip, third, cache), Error);
  ae::FrozenEncoder encoder(RunFiles(s.run_dir).ae_best());
  task::LatentTable codes_with(encoder.latent_size()), codes_without(encoder.latent_size());
  rl::encode_all_poses(env, encoder, codes_with, cache);
  rl::encode_all_poses(flat, encoder, codes_without, cache);
  EXPECT_EQ(cache_files(cache).size(), 2u) << "one strips file, one codes file";
  EXPECT_EQ(all_codes(codes_with), all_codes(codes_without));
}

}  // namespace
}  // namespace hernav
