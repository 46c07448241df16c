// Camera frames for the autoencoder, one file per split (`train.frames`, `test.frames`): the
// checkpoint container (magic, version, CRC-32) holding the RGB8 frames and, per frame, the scene,
// pose, position and heading it was taken at. `manifest.csv` beside them lists the same for people.
#pragma once
#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hernav::ae {

struct FrameDataset {
  int width = 0;
  int height = 0;
  std::vector<std::string> scenes;  // scene.yaml paths; frames refer to them by index
  std::vector<std::uint8_t> pixels;  // N x height x width x 3
  std::vector<std::int32_t> scene;
  std::vector<std::int32_t> pose;
  std::vector<std::int32_t> heading;
  std::vector<Eigen::Vector2f> position;

  std::size_t size() const { return scene.size(); }
  std::size_t frame_bytes() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3; }
  const std::uint8_t* frame(std::size_t i) const { return pixels.data() + i * frame_bytes(); }
  void add(int scene_index, int pose_index, int heading_index, const Eigen::Vector2f& at, const std::uint8_t* rgb);

  void save(const std::filesystem::path& file) const;
  // Checks everything; an empty dataset, a damaged file or inconsistent arrays are an Error.
  static FrameDataset load(const std::filesystem::path& file);
};

// The dataset folder's files: <split>.frames, split train or test (a dataset collected before the
// test rooms were named so has val.frames, read as test).
std::filesystem::path split_file(const std::filesystem::path& dataset_dir, const std::string& split);

// The training rooms' frames (indices into the train split), split into those the autoencoder
// trains on and round(share x frames) held out to choose its best checkpoint. The held-out ones
// are drawn by a shuffle seeded by the frame count alone, so every run on a dataset holds out
// the same frames; both lists ascend.
struct FrameSplit {
  std::vector<std::size_t> train;
  std::vector<std::size_t> validation;
};
FrameSplit split_frames(std::size_t frames, double validation_share);

}  // namespace hernav::ae
