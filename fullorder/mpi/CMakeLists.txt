# mpi: the flow solver's communicator (cfd::Communicator) on MPI. Built when MPI is found (with
# the parallel module); links MPI alone, never PETSc, so that a program with the serial HDF5 can
# link it.
overtake_module(mpi
  SOURCES
    src/communicator.cpp
  DEPENDS base cfd
  LIBRARIES
    MPI::MPI_CXX)
