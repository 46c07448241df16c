#include "hernav/ae/frame_dataset.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "hernav/core/error.hpp"
#include "hernav/core/rng.hpp"
#include "hernav/core/files.hpp"
#include "hernav/nn/checkpoint.hpp"

namespace hernav::ae {

void FrameDataset::add(int scene_index, int pose_index, int heading_index, const Eigen::Vector2f& at,
                       const std::uint8_t* rgb) {
  scene.push_back(scene_index);
  pose.push_back(pose_index);
  heading.push_back(heading_index);
  position.push_back(at);
  pixels.insert(pixels.end(), rgb, rgb + frame_bytes());
}

std::filesystem::path split_file(const std::filesystem::path& dataset_dir, const std::string& split) {
  const auto file = dataset_dir / (split + ".frames");
  // Datasets collected before the test rooms were called so keep them in val.frames.
  if (split == "test" && !is_file(file) && is_file(dataset_dir / "val.frames")) return dataset_dir / "val.frames";
  return file;
}

void FrameDataset::save(const std::filesystem::path& file) const {
  nn::Checkpoint c;
  const auto n = static_cast<std::int64_t>(size());
  c.put_text("kind", "hernav frames");
  std::string joined;
  for (const auto& s : scenes) joined += s + "\n";
  c.put_text("scenes", joined);
  c.put_array<std::uint8_t>("pixels", pixels, {n, height, width, 3});
  c.put_array<std::int32_t>("scene", scene, {n});
  c.put_array<std::int32_t>("pose", pose, {n});
  c.put_array<std::int32_t>("heading", heading, {n});
  std::vector<float> xz;
  for (const auto& p : position) xz.insert(xz.end(), {p.x(), p.y()});
  c.put_array<float>("position", xz, {n, 2});
  c.save(file);
}

FrameDataset FrameDataset::load(const std::filesystem::path& file) {
  std::string why;
  if (!is_file(file, &why))
    fail(file.string(), ": dataset not found (run `hernav collect` first)", why.empty() ? "" : " (" + why + ")");
  const nn::Checkpoint c = nn::Checkpoint::load(file);
  if (!c.has("kind") || c.get_text("kind") != "hernav frames") fail(file.string(), ": not a hernav frame dataset");
  FrameDataset d;
  const auto& px = c.get("pixels");
  if (px.shape.size() != 4 || px.shape[3] != 3) fail(file.string(), ": pixels must be N x H x W x 3");
  const auto n = static_cast<std::size_t>(px.shape[0]);
  if (n == 0) fail(file.string(), ": the dataset is empty");
  d.height = static_cast<int>(px.shape[1]);
  d.width = static_cast<int>(px.shape[2]);
  if (d.width < 1 || d.height < 1) fail(file.string(), ": frames have no pixels");
  d.pixels.resize(n * d.frame_bytes());
  c.read_array<std::uint8_t>("pixels", d.pixels);
  d.scene.resize(n);
  d.pose.resize(n);
  d.heading.resize(n);
  c.read_array<std::int32_t>("scene", d.scene);
  c.read_array<std::int32_t>("pose", d.pose);
  c.read_array<std::int32_t>("heading", d.heading);
  std::vector<float> xz(2 * n);
  c.read_array<float>("position", xz);
  for (std::size_t i = 0; i < n; ++i) d.position.emplace_back(xz[2 * i], xz[2 * i + 1]);
  std::istringstream lines(c.get_text("scenes"));
  for (std::string line; std::getline(lines, line);) d.scenes.push_back(line);
  for (const auto s : d.scene)
    if (s < 0 || static_cast<std::size_t>(s) >= d.scenes.size()) fail(file.string(), ": a frame names scene ", s, " of ", d.scenes.size());
  return d;
}

FrameSplit split_frames(std::size_t frames, double validation_share) {
  std::vector<std::size_t> order(frames);
  std::iota(order.begin(), order.end(), std::size_t{0});
  Rng rng(Rng::stream_seed(1, frames));
  for (std::size_t i = frames; i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);  // Fisher-Yates
  const auto held = static_cast<std::size_t>(std::lround(std::clamp(validation_share, 0.0, 1.0) * double(frames)));
  std::vector<char> is_held(frames, 0);
  for (std::size_t k = 0; k < held; ++k) is_held[order[k]] = 1;
  FrameSplit split;
  for (std::size_t i = 0; i < frames; ++i) (is_held[i] ? split.validation : split.train).push_back(i);
  return split;
}

}  // namespace hernav::ae
