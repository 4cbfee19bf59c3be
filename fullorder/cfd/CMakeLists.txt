# cfd: incompressible URANS (RNG k-epsilon) on a Cartesian grid with immersed moving bodies.
overtake_module(cfd
  SOURCES
    src/boundary_conditions.cpp
    src/communicator.cpp
    src/checkpoint.cpp
    src/flow_solver.cpp
    src/grid/grid.cpp
    src/grid/outline.cpp
    src/grid/surface.cpp
    src/immersed_boundary/immersed_boundary.cpp
    src/immersed_boundary/immersed_surface.cpp
    src/line_solver.cpp
    src/momentum/implicit_diffusion.cpp
    src/momentum/momentum_predictor.cpp
    src/pressure/pressure_corrector.cpp
    src/pressure/pressure_solver.cpp
    src/pressure/row_product.cpp
    src/pressure/separable_solver.cpp
    src/turbulence/rng_k_epsilon.cpp
  DEPENDS base
  PRIVATE_LIBRARIES
    OpenMP::OpenMP_CXX
    SuiteSparse::CHOLMOD)
# Eigen's own threading would make a product's order of sums depend on the thread count; the
# solver parallelizes over fixed blocks itself (separable_solver.cpp), so results stay bitwise
# the same with 1 and 2 threads.
target_compile_definitions(overtake_cfd PRIVATE EIGEN_DONT_PARALLELIZE)
# A fused multiply-add rounds once where a * b + c rounds twice: the kernels compiled for wider
# instruction sets than the baseline (row_product.cpp, line_solver.hpp) must round as it does.
target_compile_options(overtake_cfd PRIVATE -ffp-contract=off -fno-math-errno)
# The private headers (flow_state.hpp, line_solver.hpp) for the phase files in the concept folders.
target_include_directories(overtake_cfd PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
