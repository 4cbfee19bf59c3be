// The MPI tests' main: MPI and PETSc up for the whole process (parallel::Session), GoogleTest's
// output from rank 0 only, and the exit status every rank agrees on (a test that fails on one
// rank fails the run).
#include <gtest/gtest.h>
#include <mpi.h>

#include "overtake/parallel/distributed_poisson.hpp"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  overtake::parallel::Session session(argc, argv);
  if (session.rank() != 0) delete ::testing::UnitTest::GetInstance()->listeners().Release(::testing::UnitTest::GetInstance()->listeners().default_result_printer());
  int failed = RUN_ALL_TESTS() != 0 ? 1 : 0, any = 0;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return any;
}
