#include "hernav/rl/latent_cache.hpp"

#include <cmath>

#include "hernav/core/progress.hpp"

namespace hernav::rl {

LatentScaler LatentScaler::fit(const LatentTable& table, int scenes) {
  const auto dim = static_cast<std::size_t>(table.dim());
  std::vector<double> sum(dim, 0.0), sum2(dim, 0.0);
  double count = 0;
  for (int s = 0; s < scenes; ++s)
    for (int p = 0; p < table.poses(s); ++p) {
      const float* z = table.code(s, p);
      for (std::size_t d = 0; d < dim; ++d) sum[d] += z[d], sum2[d] += double(z[d]) * z[d];
      count += 1;
    }
  LatentScaler scaler;
  for (std::size_t d = 0; d < dim; ++d) {
    const double m = sum[d] / std::max(1.0, count);
    scaler.mean.push_back(static_cast<float>(m));
    scaler.stddev.push_back(static_cast<float>(std::sqrt(std::max(1e-8, sum2[d] / std::max(1.0, count) - m * m))));
  }
  return scaler;
}

void LatentScaler::apply(LatentTable& table) const {
  for (int s = 0; s < table.scenes(); ++s)
    for (int p = 0; p < table.poses(s); ++p) apply(table.code(s, p));
}

void LatentScaler::apply(float* z) const {
  for (std::size_t d = 0; d < mean.size(); ++d) z[d] = (z[d] - mean[d]) / stddev[d];
}

void encode_all_poses(sim::Env& env, ae::FrozenEncoder& encoder, LatentTable& table) {
  constexpr int kBatch = 64;
  std::int64_t total = 0;
  for (int s = 0; s < env.scene_count(); ++s) total += env.world(s).grid->pose_count();
  Progress progress("encode poses", total);
  std::int64_t done = 0;
  for (int s = 0; s < env.scene_count(); ++s) {
    const int poses = env.world(s).grid->pose_count();
    const int index = table.add_scene(poses);
    sim::FrameSource& frames = env.frames(s);
    std::vector<int> asked;
    std::vector<const std::uint8_t*> batch;
    for (int begin = 0; begin < poses; begin += kBatch) {
      const int end = std::min(poses, begin + kBatch);
      asked.clear();
      batch.clear();
      for (int p = begin; p < end; ++p) asked.push_back(p);
      // Drawn together (FrameSource::frames); the views stay valid until the next call.
      for (const sim::FrameView& f : frames.frames(asked)) batch.push_back(f.rgb);
      encoder.encode(batch, frames.width(), frames.height(), table.code(index, begin));
      done += end - begin;
      progress.update(done);
    }
  }
  progress.finish();
}

}  // namespace hernav::rl
