#include "hernav/pipeline/config.hpp"

#include <cstdlib>

#include "hernav/core/error.hpp"

namespace hernav::pipeline {

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("HERNAV_DATA_DIR"); env && *env) return env;
  return HERNAV_SOURCE_DIR;
}

Config load_config(const std::string& file, const std::vector<std::string>& overrides) {
  const std::filesystem::path path = file.empty() ? data_dir() / "configs" / "default.yaml" : std::filesystem::path(file);
  const auto document = config::Document::load(path, overrides);
  Config config;
  document.read_into(config);
  return config;
}

}  // namespace hernav::pipeline
