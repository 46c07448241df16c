#include "hernav/rl/latent_cache.hpp"

#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/progress.hpp"
#include "hernav/task/depth_strip.hpp"
#include "hernav/task/way_map.hpp"

namespace hernav::rl {
namespace {

constexpr char kMagic[8] = {'H', 'N', 'C', 'O', 'D', 'E', 'S', '1'};
constexpr char kMovesMagic[8] = {'H', 'N', 'M', 'O', 'V', 'E', 'S', '1'};

std::uint32_t crc_of_text(const std::string& s, std::uint32_t seed) { return crc32_of(s.data(), s.size(), seed); }

// The cache file of scene `s`: everything its table depends on, as one CRC-32 seeded with
// `what_key` (the encoder, or the depth strip's shape). Whether depth is read back changes no
// colour, so the image codes' key leaves camera.depth out.
std::filesystem::path cache_file(const std::filesystem::path& cache, std::uint32_t what_key, const sim::Env& env,
                                 int s, const char* extension, bool depth_matters) {
  sim::SimConfig config = env.config();
  config.scenes.clear();
  if (!depth_matters) config.camera.depth = false;
  std::uint32_t key = crc_of_text(config::to_yaml(config), what_key);
  key = crc_of_text(read_file(env.world(s).scene.file), key);
  key = crc_of_text(std::to_string(env.world(s).grid->pose_count()), key);
  char name[32];
  std::snprintf(name, sizeof name, "%08x.%s", key, extension);
  return cache / name;
}

// The file's codes when it holds `poses` x `dim` of them after the magic; false otherwise.
bool read_codes(const std::filesystem::path& file, int poses, int dim, float* out) {
  if (!is_file(file)) return false;
  const std::string bytes = read_file(file);
  const std::size_t floats = static_cast<std::size_t>(poses) * static_cast<std::size_t>(dim);
  std::int32_t shape[2];
  if (bytes.size() != sizeof kMagic + sizeof shape + floats * sizeof(float) ||
      std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    return false;
  std::memcpy(shape, bytes.data() + sizeof kMagic, sizeof shape);
  if (shape[0] != poses || shape[1] != dim) return false;
  std::memcpy(out, bytes.data() + sizeof kMagic + sizeof shape, floats * sizeof(float));
  return true;
}

void write_codes(const std::filesystem::path& file, int poses, int dim, const float* codes) {
  const std::int32_t shape[2] = {poses, dim};
  std::string bytes(kMagic, sizeof kMagic);
  bytes.append(reinterpret_cast<const char*>(shape), sizeof shape);
  bytes.append(reinterpret_cast<const char*>(codes), static_cast<std::size_t>(poses) * static_cast<std::size_t>(dim) * sizeof(float));
  write_file_atomic(file, bytes);
}

// A room's closed moves when the file holds them for `poses` poses after the magic; false otherwise.
bool read_moves(const std::filesystem::path& file, int poses, std::vector<std::uint32_t>& starts,
                std::vector<std::uint16_t>& moves) {
  if (!is_file(file)) return false;
  const std::string bytes = read_file(file);
  std::int32_t count = 0;
  const std::size_t head = sizeof kMovesMagic + sizeof count;
  const std::size_t starts_bytes = (static_cast<std::size_t>(poses) + 1) * sizeof(std::uint32_t);
  if (bytes.size() < head + starts_bytes || std::memcmp(bytes.data(), kMovesMagic, sizeof kMovesMagic) != 0) return false;
  std::memcpy(&count, bytes.data() + sizeof kMovesMagic, sizeof count);
  if (count != poses) return false;
  starts.resize(static_cast<std::size_t>(poses) + 1);
  std::memcpy(starts.data(), bytes.data() + head, starts_bytes);
  if (bytes.size() != head + starts_bytes + std::size_t{starts.back()} * sizeof(std::uint16_t)) return false;
  moves.resize(starts.back());
  std::memcpy(moves.data(), bytes.data() + head + starts_bytes, moves.size() * sizeof(std::uint16_t));
  return true;
}

void write_moves(const std::filesystem::path& file, const std::vector<std::uint32_t>& starts,
                 const std::vector<std::uint16_t>& moves) {
  const auto count = static_cast<std::int32_t>(starts.size() - 1);
  std::string bytes(kMovesMagic, sizeof kMovesMagic);
  bytes.append(reinterpret_cast<const char*>(&count), sizeof count);
  bytes.append(reinterpret_cast<const char*>(starts.data()), starts.size() * sizeof(std::uint32_t));
  bytes.append(reinterpret_cast<const char*>(moves.data()), moves.size() * sizeof(std::uint16_t));
  write_file_atomic(file, bytes);
}

// The frames of a room's poses 0 .. poses - 1, drawn 64 at a time (FrameSource::frames; the views
// stay valid until the next call): `each` gets the batch's first pose and its views.
void render_in_batches(sim::FrameSource& frames, int poses,
                       const std::function<void(int first, const std::vector<sim::FrameView>& views)>& each) {
  constexpr int kBatch = 64;
  std::vector<int> asked;
  for (int begin = 0; begin < poses; begin += kBatch) {
    asked.clear();
    for (int p = begin; p < std::min(poses, begin + kBatch); ++p) asked.push_back(p);
    each(begin, frames.frames(asked));
  }
}

// One table entry per scene of `env`, filled from cache/<key>.<extension> when the file is there
// and whole, else batch by batch from the frames drawn together (FrameSource::frames; the views
// stay valid until the next call) and then written there. `fill` writes the rows of `views`,
// which are the poses from `first` on. Returns how many rooms came from the cache.
int fill_all_poses(sim::Env& env, task::LatentTable& table, const std::filesystem::path& cache, std::uint32_t key,
                   const char* extension, bool depth_matters, const char* what,
                   const std::function<void(const std::vector<sim::FrameView>& views, float* rows)>& fill) {
  if (!cache.empty()) make_directories(cache);
  std::int64_t total = 0;
  for (int s = 0; s < env.scene_count(); ++s) total += env.world(s).grid->pose_count();
  Progress progress(what, total);
  std::int64_t done = 0;
  int cached = 0;
  for (int s = 0; s < env.scene_count(); ++s) {
    const int poses = env.world(s).grid->pose_count();
    const int index = table.add_scene(poses);
    const std::filesystem::path file =
        cache.empty() ? std::filesystem::path() : cache_file(cache, key, env, s, extension, depth_matters);
    if (!file.empty() && read_codes(file, poses, table.dim(), table.code(index, 0))) {
      ++cached;
      done += poses;
      progress.update(done);
      continue;
    }
    render_in_batches(env.frames(s), poses, [&](int first, const std::vector<sim::FrameView>& views) {
      fill(views, table.code(index, first));
      done += static_cast<std::int64_t>(views.size());
      progress.update(done);
    });
    if (!file.empty()) write_codes(file, poses, table.dim(), table.code(index, 0));
  }
  progress.finish();
  return cached;
}

}  // namespace

void encode_all_poses(sim::Env& env, ae::FrozenEncoder& encoder, task::LatentTable& table,
                      const std::filesystem::path& cache) {
  std::uint32_t encoder_key = 0;
  if (!cache.empty()) {
    const std::string weights = read_file(encoder.file());
    encoder_key = crc_of_text(std::string(config::name_of(encoder.precision())), crc32_of(weights.data(), weights.size()));
  }
  std::vector<const std::uint8_t*> batch;
  const int cached = fill_all_poses(env, table, cache, encoder_key, "codes", false, "encode poses",
                                    [&](const std::vector<sim::FrameView>& views, float* rows) {
                                      batch.clear();
                                      for (const sim::FrameView& f : views) batch.push_back(f.rgb);
                                      encoder.encode(batch, views.front().width, views.front().height, rows);
                                    });
  if (!cache.empty()) log::info("encode poses: ", cached, " of ", env.scene_count(), " rooms from ", cache.string());
}

void strip_all_poses(sim::Env& env, const task::DepthStripConfig& strip, task::LatentTable& table,
                     const std::filesystem::path& cache) {
  if (table.dim() != strip.size()) fail("depth strips: a table of ", table.dim(), " numbers for ", strip.size());
  if (!env.config().camera.depth)
    fail("rl.depth_strip: the camera renders no depth; set sim.camera.depth=true (configs load it so)");
  const std::uint32_t strip_key = crc_of_text(config::to_yaml(strip), 0);
  fill_all_poses(env, table, cache, strip_key, "strips", true, "depth strips",
                 [&](const std::vector<sim::FrameView>& views, float* rows) {
                   for (const sim::FrameView& f : views) {
                     task::pool_depth_strip(f.depth, f.width, f.height, strip, rows);
                     rows += strip.size();
                   }
                 });
}

void close_all_poses(sim::Env& env, task::LatentTable& table, const std::filesystem::path& cache) {
  if (table.scenes() != env.scene_count()) fail("closed moves: a table of ", table.scenes(), " rooms for ", env.scene_count());
  if (!env.config().camera.depth)
    fail("rl.map_way: the camera renders no depth; set sim.camera.depth=true (configs load it so)");
  const task::WayGeometry geometry = task::way_geometry(env.config());
  if (!cache.empty()) make_directories(cache);
  std::int64_t total = 0;
  for (int s = 0; s < env.scene_count(); ++s) total += env.world(s).grid->pose_count();
  Progress progress("closed moves", total);
  std::int64_t done = 0;
  std::vector<std::uint16_t> pose_moves;
  for (int s = 0; s < env.scene_count(); ++s) {
    const int poses = env.world(s).grid->pose_count();
    // Version 1 of the map's rules (task/way_map.cpp); the body and camera are in the sim config.
    const std::filesystem::path file = cache.empty() ? std::filesystem::path() : cache_file(cache, 1, env, s, "moves", true);
    std::vector<std::uint32_t> starts;
    std::vector<std::uint16_t> moves;
    if (file.empty() || !read_moves(file, poses, starts, moves)) {
      starts.assign(1, 0);
      moves.clear();
      render_in_batches(env.frames(s), poses, [&](int first, const std::vector<sim::FrameView>& views) {
        for (std::size_t k = 0; k < views.size(); ++k) {
          const sim::FrameView& f = views[k];
          if (f.width != geometry.width || f.height != geometry.height)
            fail("closed moves: a ", f.width, " x ", f.height, " depth image for a ", geometry.width, " x ", geometry.height, " camera");
          task::closed_moves(f.depth, sim::NavGrid::pose_heading(first + static_cast<int>(k)), geometry, pose_moves);
          moves.insert(moves.end(), pose_moves.begin(), pose_moves.end());
          starts.push_back(static_cast<std::uint32_t>(moves.size()));
        }
        progress.update(done + first + static_cast<std::int64_t>(views.size()));
      });
      if (!file.empty()) write_moves(file, starts, moves);
    }
    done += poses;
    progress.update(done);
    table.set_closed_moves(s, std::move(starts), std::move(moves));
  }
  progress.finish();
}

}  // namespace hernav::rl
