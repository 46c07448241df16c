// `hernav bench <what>`: speed and memory benchmarks, each in its own file.
#include "hernav/cli/cli.hpp"

namespace hernav::cli {

void add_bench_command(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "measure speed (and memory) of hernav's parts");
  bench->require_subcommand(1);
  add_bench_sim(*bench);
  add_bench_nn(*bench);
  add_bench_drqn(*bench);
}

}  // namespace hernav::cli
