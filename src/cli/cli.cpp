#include "hernav/cli/cli.hpp"

#include <cstdio>

#include "hernav/core/error.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/core/stop_request.hpp"

namespace hernav::cli {

Config ConfigOptions::load() const {
  Config config = pipeline::load_config(file, overrides);
  if (!run_dir.empty()) config.run_dir = run_dir;
  return config;
}

Config ConfigOptions::load_for_run() const {
  const std::filesystem::path own = RunFiles(run_dir).config();
  if (!file.empty() || run_dir.empty() || !std::filesystem::is_regular_file(own)) return load();
  log::info("the run folder's own config: ", own.string());
  Config config = pipeline::load_config(own.string(), overrides);
  config.run_dir = run_dir;
  return config;
}

void add_config_options(CLI::App& command, ConfigOptions& options, bool with_run_dir) {
  command.add_option("config", options.file, "config file (YAML); default: the bundled configs/default.yaml");
  command.add_option("--set", options.overrides, "override a config key: --set sim.grid_size=0.25 (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  if (with_run_dir)
    command.add_option("--run-dir", options.run_dir, "run folder shared by collect, train-ae, train and eval");
}

namespace {

// The command line that continues a stopped command: the same words, less --restart (which
// would start over), each quoted for the shell where it needs it.
std::string resume_command(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--restart") continue;
    const bool plain = !word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                               "0123456789_-+=.,/:@%") == std::string::npos;
    std::string quoted = "'";
    for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += (line.empty() ? "" : " ") + (plain ? word : quoted + "'");
  }
  return line;
}

}  // namespace

int run_cli(int argc, const char* const* argv) {
  CLI::App app{"hernav: indoor visual navigation with a recurrent double-Q network and hindsight replay"};
  app.name("hernav");
  app.set_version_flag("--version", std::string("hernav ") + HERNAV_VERSION);
  app.require_subcommand(1);
  bool quiet = false, verbose = false;
  app.add_flag("-q,--quiet", quiet, "print only results and errors");
  app.add_flag("-v,--verbose", verbose, "print debugging detail");
  app.parse_complete_callback([&] {
    log::set_level(quiet ? log::Level::quiet : verbose ? log::Level::debug : log::Level::info);
  });

  add_config_command(app);
  add_render_command(app);
  add_map_command(app);
  add_gen_scenes_command(app);
  add_collect_command(app);
  add_train_ae_command(app);
  add_train_command(app);
  add_eval_command(app);
  add_episodes_command(app);
  add_experiment_command(app);
  add_bench_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11 errors (unknown command or option, missing value): exit code 2, as usage errors do.
    app.exit(e);
    return 2;
  } catch (const Stopped& e) {
    // A graceful stop (core/stop_request.hpp): what was saved, how to go on, 128 + the signal.
    const std::string resume = resume_command(argc, argv) + (e.resume_args().empty() ? "" : " " + e.resume_args());
    std::fprintf(stderr, "hernav: %s; resume with: %s\n", e.what(), resume.c_str());
    return 128 + e.signal();
  } catch (const Error& e) {
    std::fprintf(stderr, "hernav: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hernav: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace hernav::cli
