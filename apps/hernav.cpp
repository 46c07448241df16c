// The hernav executable: everything lives in the library; this only hands over the arguments,
// inside an MPI session when mpirun or srun started the process (docs/scaling.md).
#include <csignal>
#include <cstdio>
#include <exception>
#include <optional>

#include "hernav/cli/run_cli.hpp"
#include "hernav/core/float_mode.hpp"
#include "hernav/core/mpi.hpp"

int main(int argc, char** argv) {
  hernav::flush_subnormals_to_zero();  // why: include/hernav/core/float_mode.hpp
  // Past a file-size limit (ulimit -f) a write then fails with EFBIG, which the writers report
  // as one line naming the file, instead of the process dying of SIGXFSZ mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
  std::optional<hernav::mpi::Session> mpi;
  try {
    mpi.emplace(&argc, &argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hernav: error: %s\n", e.what());
    return 1;
  }
  const int code = hernav::cli::run_cli(argc, argv);
  // A failure on one rank would leave the others waiting in a collective: end them all. A
  // graceful stop (exit code 128 + the signal) was agreed by every rank, which all saved.
  const bool stopped = code > 128;
  if (code != 0 && !stopped && hernav::mpi::active()) hernav::mpi::abort(code);
  return code;
}
