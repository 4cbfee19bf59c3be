# cfd: incompressible URANS (RNG k-epsilon) on a Cartesian grid with immersed moving bodies.
overtake_module(cfd
  SOURCES
    src/boundary_conditions.cpp
    src/checkpoint.cpp
    src/flow_solver.cpp
    src/grid.cpp
    src/immersed_boundary.cpp
    src/immersed_surface.cpp
    src/implicit_diffusion.cpp
    src/momentum_predictor.cpp
    src/outline.cpp
    src/pressure_corrector.cpp
    src/pressure_solver.cpp
    src/separable_solver.cpp
    src/surface.cpp
    src/turbulence.cpp
  DEPENDS base
  PRIVATE_LIBRARIES
    OpenMP::OpenMP_CXX
    SuiteSparse::CHOLMOD)
# Eigen's own threading would make a product's order of sums depend on the thread count; the
# solver parallelizes over fixed blocks itself (separable_solver.cpp), so results stay bitwise
# the same with 1 and 2 threads.
target_compile_definitions(overtake_cfd PRIVATE EIGEN_DONT_PARALLELIZE)
