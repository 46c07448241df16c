// A thin wrapper over the few MPI calls data-parallel training needs (Open MPI; built with
// -DHERNAV_MPI=ON). Without MPI, or when hernav was not started by mpirun/srun, there is one
// rank: rank() is 0, size() is 1 and every collective is a no-op, so callers need no #ifdefs.
#pragma once
#include <cstddef>
#include <span>
#include <vector>

namespace hernav::mpi {

// Initialises MPI when the process was launched by mpirun or srun (their environment variables
// say so) and finalises it at the end. A launch with several processes of a binary built without
// MPI is an Error: every process would train alone and write the same files.
class Session {
 public:
  Session(int* argc, char*** argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

 private:
  bool initialised_ = false;
};

// While it lives, this process works as a rank of its own: rank() 0, size() 1, collectives
// no-ops. For ranks that do independent work (`hernav experiment` under mpirun runs one shard per
// rank), so the stages they call train alone instead of with the other ranks.
class Solo {
 public:
  Solo();
  ~Solo();
  Solo(const Solo&) = delete;
  Solo& operator=(const Solo&) = delete;

 private:
  int saved_rank_, saved_size_;
};

int rank();
int size();
bool active();  // size() > 1

void barrier();
// In place: the element-wise mean over ranks (the same bits on every rank).
void allreduce_mean(float* data, std::size_t n);
void allreduce_sum(std::span<double> data);
void allreduce_min(std::span<double> data);
void allreduce_max(std::span<double> data);
// Every rank's `mine`, concatenated in rank order, on every rank (lengths may differ).
std::vector<double> allgather(std::span<const double> mine);
// Ends every rank (after an error on one, so the others do not wait in a collective forever).
[[noreturn]] void abort(int code);

}  // namespace hernav::mpi
