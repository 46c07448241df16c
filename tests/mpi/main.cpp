// GoogleTest under mpirun: every rank runs the same tests inside one MPI session; a test that
// fails on any rank fails the program (mpirun returns the first non-zero exit).
#include <gtest/gtest.h>

#include "hernav/core/mpi.hpp"

int main(int argc, char** argv) {
  hernav::mpi::Session session(&argc, &argv);
  testing::InitGoogleTest(&argc, argv);
  // Only rank 0 prints GoogleTest's report; the others' failures still set their exit code.
  if (hernav::mpi::rank() != 0) {
    auto& listeners = testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
