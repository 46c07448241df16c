// `hernav eval [config.yaml] [--checkpoint C] [--scene S] [--episodes N] [--json]`.
#include <iostream>

#include "hernav/cli/cli.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/log.hpp"
#include "hernav/pipeline/stages.hpp"

namespace hernav::cli {

void add_eval_command(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    std::string checkpoint;
    std::vector<std::string> scenes;
    int episodes = 0;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand("eval", "greedy evaluation of a trained agent (a collision fails the episode)");
  add_config_options(*command, options->config, /*with_run_dir=*/true);
  command->add_option("--checkpoint", options->checkpoint, "agent checkpoint (default: <run-dir>/agent_latest.ckpt)")
      ->check(CLI::ExistingFile);
  command->add_option("--scene", options->scenes, "scene.yaml to evaluate on, e.g. one it was not trained on (repeatable)")
      ->check(CLI::ExistingFile);
  command->add_option("--episodes", options->episodes, "greedy episodes (default: rl.eval.episodes)")->check(CLI::Range(1, 10000000));
  command->add_flag("--json", options->json, "print the metrics as one JSON object");
  command->callback([options] {
    const Config config = options->config.load();
    rl::EvalRequest request;
    request.checkpoint = options->checkpoint;
    for (const auto& s : options->scenes) request.scenes.emplace_back(s);
    request.episodes = options->episodes;
    const auto result = pipeline::eval(config, request);
    const auto& m = result.metrics;
    if (options->json) {
      std::cout << rl::metrics_json(m) << "\n";
    } else {
      // Each rate with its 95 % Wilson interval.
      const auto rate = [](double r, const Interval& ci) { return cat(r, " [", ci.low, ", ", ci.high, "]"); };
      std::cout << "episodes " << m.episodes << ": success " << rate(m.success_rate, m.success_ci95) << ", collision "
                << rate(m.collision_rate, m.collision_ci95) << ", time-out " << rate(m.timeout_rate, m.timeout_ci95)
                << ", SPL " << m.spl << ", F1 " << m.f1 << ", mean steps of successes " << m.mean_steps_success << "\n";
    }
    const auto run = [](const std::string& id) { return id.empty() ? std::string() : " (run " + id + ")"; };
    log::info("eval: ", result.agent.string(), run(result.agent_run), " on the encoder ", result.encoder.string(),
              run(result.encoder_run), "; figures and eval.json in ", result.output.string());
  });
}

}  // namespace hernav::cli
