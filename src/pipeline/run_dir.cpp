#include "hernav/pipeline/run_dir.hpp"

#include "hernav/core/files.hpp"
#include "hernav/core/mpi.hpp"
#include "hernav/core/run_files.hpp"

namespace hernav::pipeline {

std::filesystem::path run_folder(const Config& config) {
  return std::filesystem::absolute(config.run_dir).lexically_normal();
}

PreparedRun prepare_run_dir(Config& config, std::string_view command) {
  // The precision and the convolutions' library as this machine runs them (auto becomes fp32 or
  // bf16, eigen or onednn), so the file says what ran.
  config.precision = nn::resolve_precision(config.precision);
  config.conv_library = nn::resolve_conv_library(config.conv_library);
  PreparedRun run{run_folder(config), std::nullopt};
  make_directories(run.dir);
  if (mpi::rank() != 0) return run;  // under MPI rank 0 alone writes the run's files
  run.lock.emplace(run.dir, command);
  write_file_atomic(RunFiles(run.dir).config(),
                    "# The full config of this run, every default filled in; `hernav <command> this-file` reruns it.\n" +
                        config::to_yaml(config));
  return run;
}

}  // namespace hernav::pipeline
