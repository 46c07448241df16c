// `hernav map scene.yaml -o map.png`: the top-down map with obstacles, reachable cells (the
// held-out validation goals in orange), start.
#include <opencv2/imgproc.hpp>

#include "hernav/cli/cli.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/log.hpp"
#include "hernav/plot/plot.hpp"
#include "hernav/sim/top_down_map.hpp"
#include "hernav/task/goal_split.hpp"

namespace hernav::cli {

void add_map_command(CLI::App& app) {
  struct Options {
    std::string scene;
    std::string output = "map.png";
    double scale = 80.0;
    ConfigOptions config;
  };
  auto options = std::make_shared<Options>();
  auto* map = app.add_subcommand(
      "map", "draw a scene's top-down map: obstacles, reachable cells (held-out validation goals in orange), start");
  map->add_option("scene", options->scene, "scene.yaml")->required()->check(CLI::ExistingFile);
  map->add_option("-o,--output", options->output, "PNG file to write");
  map->add_option("--scale", options->scale, "pixels per metre")->check(CLI::Range(10.0, 1000.0));
  map->add_option("--config", options->config.file, "config for the grid and agent (sim.*) and the goal split (task.goal_split)");
  map->add_option("--set", options->config.overrides, "override a config key (repeatable)")->type_name("KEY=VALUE");
  map->callback([options] {
    const Config config = options->config.load();
    const auto world = sim::load_scene_world(options->scene, config.sim);
    const task::GoalCells goals = task::split_goal_cells(*world->grid, config.task.goal_split);
    sim::TopDownMap drawn = sim::draw_top_down_map(*world, config.sim.agent_height, options->scale, &goals.is_validation);
    const std::string split =
        cat(goals.validation.size(), " held-out goals (", goals.held_out_blocks, "/", goals.blocks, " blocks)");
    const std::string caption = world->scene.name + ": " + std::to_string(world->grid->cell_count()) +
                                " reachable cells at " + std::to_string(config.sim.grid_size).substr(0, 4) + " m, " + split;
    cv::putText(drawn.image, caption, {14, drawn.image.rows - 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
    plot::write_png(options->output, drawn.image);
    log::info("wrote ", options->output, ": ", world->grid->cell_count(), " reachable cells, ", split);
  });
}

}  // namespace hernav::cli
