// Helpers shared by the simulator tests: the small test room and scratch folders.
#pragma once
#include <filesystem>
#include <fstream>
#include <string>

#include "hernav/core/rng.hpp"
#include "hernav/sim/env.hpp"
#include "hernav/sim/sim_config.hpp"

namespace hernav::test {

inline std::filesystem::path small_room() { return std::filesystem::path(HERNAV_TEST_DATA) / "small_room" / "scene.yaml"; }

inline std::filesystem::path default_scene() {
  return std::filesystem::path(HERNAV_SOURCE_DIR) / "scenes" / "living_room" / "scene.yaml";
}

inline sim::SimConfig small_room_config() {
  sim::SimConfig config;
  config.scenes = {config::Path{small_room().string()}};
  config.camera.width = 64;
  config.camera.height = 64;
  return config;
}

// Puts the agent at a random pose of the env's first scene.
inline void place_at_random(sim::Env& env, Rng& rng) {
  env.place(0, static_cast<int>(rng.below(static_cast<std::uint64_t>(env.world(0).grid->pose_count()))));
}

// A fresh folder under the system temp dir, removed when the object goes.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / ("hernav_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace hernav::test
