// The pressure Poisson operator of the flow solver, as its one-process CHOLMOD path assembles it
// (fullorder/cfd/src/pressure/pressure_corrector.cpp): -L, the MAC Laplacian div(grad) on the
// stretched grid with every row multiplied by its cell's volume (area in 2D), so symmetric; zero
// gradient on inflow and slip sides, phi = 0 on outflow faces (the half cell on the diagonal), the
// wrap on periodic axes; with no outflow side cell 0 is pinned (its row and column the identity).
// Public so that other solvers of the same equation (the MPI module) can be checked against it.
#pragma once

#include <array>
#include <vector>

#include "overtake/cfd/flow_solver.hpp"
#include "overtake/cfd/grid.hpp"

namespace overtake::cfd {

/// Triplets of the lower triangle and the diagonal; cells numbered (k ny + j) nx + i.
struct PressureOperator {
  int n = 0;
  std::vector<int> rows, cols;
  std::vector<double> values;
};

/// `bc` in the solver's side order (x_min, x_max, y_min, y_max, z_min, z_max); an axis is
/// periodic when both its sides are (BoundaryKind::periodic).
PressureOperator pressure_operator(const Grid& grid, const std::array<BoundaryKind, 6>& bc);

}  // namespace overtake::cfd
