// `hernav config show [config.yaml] [--set ...]`: prints the resolved config as YAML.
#include <iostream>

#include "hernav/cli/cli.hpp"

namespace hernav::cli {

void add_config_command(CLI::App& app) {
  auto* config = app.add_subcommand("config", "inspect configuration files");
  config->require_subcommand(1);
  auto* show = config->add_subcommand("show", "print the resolved config (file + defaults + --set)");
  auto options = std::make_shared<ConfigOptions>();
  add_config_options(*show, *options, /*with_run_dir=*/true);
  show->callback([options] {
    Config resolved = options->load();
    std::cout << config::to_yaml(resolved);
  });
}

}  // namespace hernav::cli
