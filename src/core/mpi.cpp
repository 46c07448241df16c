#include "hernav/core/mpi.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>

#include "hernav/core/error.hpp"

#if HERNAV_HAVE_MPI
#include <mpi.h>
#endif

namespace hernav::mpi {
namespace {

// The process count mpirun (Open MPI, MPICH/Hydra) or srun (PMIx, Slurm) announces; 0 when the
// process was started by neither.
int launched_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) return std::atoi(v);
  if (std::getenv("PMIX_RANK") || std::getenv("PMI_RANK")) return 1;  // size unknown: let MPI say
  return 0;
}

int rank_ = 0, size_ = 1;

}  // namespace

Session::Session(int* argc, char*** argv) {
  const int launched = launched_size();
#if HERNAV_HAVE_MPI
  if (launched == 0) return;  // a plain start trains alone, as without MPI
  int already = 0;
  MPI_Initialized(&already);
  if (already) return;
  MPI_Init(argc, argv);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
  (void)argc;
  (void)argv;
  if (launched > 1)
    fail("started as one of ", launched, " MPI processes, but this hernav was built without MPI "
         "(configure with -DHERNAV_MPI=ON, or run it without mpirun)");
#endif
}

Session::~Session() {
#if HERNAV_HAVE_MPI
  if (initialised_) MPI_Finalize();
#endif
  rank_ = 0;
  size_ = 1;
}

Solo::Solo() : saved_rank_(rank_), saved_size_(size_) {
  rank_ = 0;
  size_ = 1;
}

Solo::~Solo() {
  rank_ = saved_rank_;
  size_ = saved_size_;
}

int rank() { return rank_; }
int size() { return size_; }
bool active() { return size_ > 1; }

void barrier() {
#if HERNAV_HAVE_MPI
  if (active()) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

void allreduce_mean(float* data, std::size_t n) {
#if HERNAV_HAVE_MPI
  if (!active()) return;
  // MPI counts are ints: large buffers go in slices.
  constexpr std::size_t slice = std::size_t(1) << 30;
  for (std::size_t at = 0; at < n; at += slice)
    MPI_Allreduce(MPI_IN_PLACE, data + at, static_cast<int>(std::min(slice, n - at)), MPI_FLOAT, MPI_SUM,
                  MPI_COMM_WORLD);
  const float scale = 1.0f / static_cast<float>(size_);
  for (std::size_t i = 0; i < n; ++i) data[i] *= scale;
#else
  (void)data;
  (void)n;
#endif
}

namespace {
#if HERNAV_HAVE_MPI
void allreduce_doubles(std::span<double> data, MPI_Op op) {
  if (active() && !data.empty())
    MPI_Allreduce(MPI_IN_PLACE, data.data(), static_cast<int>(data.size()), MPI_DOUBLE, op, MPI_COMM_WORLD);
}
#endif
}  // namespace

#if HERNAV_HAVE_MPI
void allreduce_sum(std::span<double> data) { allreduce_doubles(data, MPI_SUM); }
void allreduce_min(std::span<double> data) { allreduce_doubles(data, MPI_MIN); }
void allreduce_max(std::span<double> data) { allreduce_doubles(data, MPI_MAX); }
#else
void allreduce_sum(std::span<double>) {}
void allreduce_min(std::span<double>) {}
void allreduce_max(std::span<double>) {}
#endif

std::vector<double> allgather(std::span<const double> mine) {
#if HERNAV_HAVE_MPI
  if (active()) {
    const int count = static_cast<int>(mine.size());
    std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
    MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    int total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[static_cast<std::size_t>(r)] = total;
      total += counts[static_cast<std::size_t>(r)];
    }
    std::vector<double> all(static_cast<std::size_t>(total));
    MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                   MPI_COMM_WORLD);
    return all;
  }
#endif
  return std::vector<double>(mine.begin(), mine.end());
}

void abort(int code) {
#if HERNAV_HAVE_MPI
  if (active()) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

}  // namespace hernav::mpi
