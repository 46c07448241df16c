// `hernav eval [config.yaml] [--run-dir D] [--checkpoint C] [--scene S | --episodes-file F]
// [--goals G ...] [--episodes N] [--output O] [--json]`.
#include <filesystem>
#include <iostream>
#include <optional>

#include "hernav/cli/cli.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/json_writer.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/pipeline/run_dir.hpp"
#include "hernav/pipeline/stages.hpp"

namespace hernav::cli {

void add_eval_command(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    std::string checkpoint;
    std::vector<std::string> scenes;
    std::vector<std::string> goals;
    int episodes = 0;
    std::string episodes_file;
    std::string output;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand("eval", "greedy evaluation of a trained agent (a collision fails the episode)");
  add_config_options(*command, options->config, /*with_run_dir=*/true);
  command->add_option("--checkpoint", options->checkpoint, "agent checkpoint (default: <run-dir>/agent_latest.ckpt)")
      ->check(CLI::ExistingFile);
  command->add_option("--scene", options->scenes, "scene.yaml to evaluate on, e.g. one it was not trained on (repeatable)")
      ->check(CLI::ExistingFile);
  command->add_option("--goals", options->goals,
                      "goals to evaluate on: train, validation (held-out goal blocks, task.goal_split) or any; "
                      "repeatable, each into <run-dir>/eval-<goals> (default: rl.eval.goals, into <run-dir>/eval)")
      ->check(CLI::IsMember(config::word_list<task::GoalSet>()));
  auto* count =
      command->add_option("--episodes", options->episodes, "greedy episodes (default: rl.eval.episodes)")->check(CLI::Range(1, 10000000));
  command
      ->add_option("--episodes-file", options->episodes_file,
                   "the episodes of a file `hernav episodes` wrote, in its rooms (instead of --scene, --goals, --episodes)")
      ->check(CLI::ExistingFile)
      ->excludes("--scene")
      ->excludes("--goals")
      ->excludes(count);
  command->add_option("--output", options->output,
                      "folder for eval.json, episodes.csv and the figures (default: <run-dir>/eval, or "
                      "runs/eval-<folder> for a shipped agent such as models/general)");
  command->add_flag("--json", options->json, "print the metrics as one JSON object");
  command->callback([options] {
    const Config config = options->config.load_for_run();
    std::filesystem::path output = options->output;
    const std::filesystem::path run_dir = pipeline::run_folder(config);
    // A shipped agent's folder stays as committed.
    if (output.empty() && std::filesystem::is_regular_file(RunFiles(run_dir).shipped())) {
      std::filesystem::path folder = std::filesystem::absolute(run_dir).lexically_normal();
      if (folder.filename().empty()) folder = folder.parent_path();  // "models/general/"
      output = std::filesystem::path("runs") / ("eval-" + folder.filename().string());
    }
    std::vector<std::optional<task::GoalSet>> sets;
    for (const auto& g : options->goals) sets.push_back(config::from_name<task::GoalSet>(g));  // checked by IsMember
    if (sets.empty()) sets.emplace_back();  // rl.eval.goals
    JsonObject all;
    for (const auto& goals : sets) {
      rl::EvalRequest request;
      request.checkpoint = options->checkpoint;
      for (const auto& s : options->scenes) request.scenes.emplace_back(s);
      request.episodes = options->episodes;
      request.goals = goals;
      request.episodes_file = options->episodes_file;
      request.output = output;
      if (sets.size() > 1)
        request.output = (output.empty() ? run_dir : output) / ("eval-" + std::string(config::name_of(*goals)));
      const auto result = pipeline::eval(config, request);
      const auto& m = result.metrics;
      const std::string name = options->episodes_file.empty() ? std::string(config::name_of(result.goals))
                                                              : "episodes-file";
      if (options->json && sets.size() > 1) {
        all.add_raw(name, task::metrics_json(m));
      } else if (options->json) {
        std::cout << task::metrics_json(m) << "\n";
      } else {
        // Each rate with its 95 % Wilson interval.
        const auto rate = [](double r, const Interval& ci) { return cat(r, " [", ci.low, ", ", ci.high, "]"); };
        std::cout << name << " goals, episodes " << m.episodes << ": success " << rate(m.success_rate, m.success_ci95)
                  << ", collision " << rate(m.collision_rate, m.collision_ci95) << ", time-out "
                  << rate(m.timeout_rate, m.timeout_ci95) << ", SPL " << m.spl << ", F1 " << m.f1
                  << ", mean steps of successes " << m.mean_steps_success << "\n";
        const auto& n = result.metrics_collisions_not_fatal;
        std::cout << "  with collisions not ending the episode: success " << rate(n.success_rate, n.success_ci95)
                  << ", time-out " << rate(n.timeout_rate, n.timeout_ci95) << ", SPL " << n.spl << "\n";
      }
      const auto run = [](const std::string& id) { return id.empty() ? std::string() : " (run " + id + ")"; };
      log::info("eval: ", name, " goals: ", result.agent.string(), run(result.agent_run), " on the encoder ",
                result.encoder.string(), run(result.encoder_run), "; figures, eval.json and episodes.csv in ",
                result.output.string());
    }
    if (options->json && sets.size() > 1) std::cout << all.str() << "\n";  // one object keyed by set
  });
}

}  // namespace hernav::cli
