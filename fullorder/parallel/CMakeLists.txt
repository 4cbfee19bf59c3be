# parallel: the full order across MPI ranks on PETSc (DMDA decomposition, KSP solves). Built when
# PETSc and MPI are found (Debian's petsc-dev and libopenmpi-dev, which libsundials-dev brings).
# Never links the serial HDF5: Debian's PETSc links the OpenMPI build of HDF5, and the two cannot
# share a process.
overtake_module(parallel
  SOURCES
    src/distributed_poisson.cpp
  DEPENDS base cfd
  LIBRARIES
    MPI::MPI_CXX
    PkgConfig::PETSC)
