#include <gtest/gtest.h>

#include "hernav/pipeline/run_dir.hpp"
#include "hernav/core/files.hpp"

namespace hernav {
namespace {

TEST(RunDir, WritesAResolvedConfigThatLoadsBackTheSame) {
  const auto dir = std::filesystem::temp_directory_path() / ("hernav_run_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  pipeline::Config config = pipeline::load_config("", {"sim.grid_size=0.25", "seed=9"});
  config.run_dir = (dir / "nested" / "run").string();
  const auto made = pipeline::prepare_run_dir(config, "test");
  const auto resolved = made.dir / "config.resolved.yaml";
  ASSERT_TRUE(std::filesystem::exists(resolved));
  const pipeline::Config back = pipeline::load_config(resolved.string(), {});
  EXPECT_EQ(back.seed, 9);
  EXPECT_DOUBLE_EQ(back.sim.grid_size, 0.25);
  EXPECT_EQ(back.sim.scenes.size(), config.sim.scenes.size());
  EXPECT_EQ(back.sim.scenes[0].value, config.sim.scenes[0].value);
  EXPECT_EQ(config::to_yaml(back), config::to_yaml(config));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hernav
