#include "hernav/rl/latent_cache.hpp"

#include "hernav/core/progress.hpp"

namespace hernav::rl {

void encode_all_poses(sim::Env& env, ae::FrozenEncoder& encoder, task::LatentTable& table) {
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
