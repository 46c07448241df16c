#include "hernav/pipeline/run_dir.hpp"

#include "hernav/core/files.hpp"
#include "hernav/core/mpi.hpp"

namespace hernav::pipeline {

std::filesystem::path run_folder(const Config& config) {
  return std::filesystem::absolute(config.run_dir).lexically_normal();
}

std::filesystem::path prepare_run_dir(Config& config) {
  // The precision as this machine runs it (auto becomes fp32 or bf16), so the file says what ran.
  config.precision = nn::resolve_precision(config.precision);
  const std::filesystem::path dir = run_folder(config);
  make_directories(dir);
  if (mpi::rank() != 0) return dir;  // under MPI rank 0 alone writes the run's files
  write_file_atomic(dir / "config.resolved.yaml",
                    "# The full config of this run, every default filled in; `hernav <command> this-file` reruns it.\n" +
                        config::to_yaml(config));
  return dir;
}

}  // namespace hernav::pipeline
