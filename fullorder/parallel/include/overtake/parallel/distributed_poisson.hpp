// The full order's pressure Poisson equation across MPI ranks, on PETSc.
//
// The operator is the CFD's (fullorder/cfd/src/pressure/pressure_corrector.cpp): the MAC Laplacian
// div(grad) on the stretched Cartesian grid, every row multiplied by its cell's volume (area in
// 2D), so that -L is symmetric and, with a zero-value side, positive definite:
//   row c:  sum over faces f of  A_f / g_f (phi_c - phi_nb)  [+ A_f / (h_c / 2) phi_c on a zero-value side]
// (A_f the face area, g_f the centre gap across it, h_c the cell's size normal to the side); zero
// gradient on walls, inflow and slip sides, the wrap on periodic ones; with no zero-value side
// cell 0 is pinned (its row and column the identity), as in the one-process solver.
//
// The grid is a PETSc DMDA (2D or 3D, star stencil of width 1, periodic where the side is): it
// decides the block of cells each rank owns and exchanges one layer of ghosts. The matrix is
// assembled once per grid from the owned rows; a solve is PETSc's conjugate gradients with the
// preconditioner of the options (hypre's BoomerAMG by default, or PETSc's GAMG, or block Jacobi
// with incomplete Cholesky), to a relative residual of `relative_tolerance`.
#pragma once

#include <mpi.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "overtake/cfd/grid.hpp"

namespace overtake::parallel {

/// What a side of the domain imposes on the pressure correction.
enum class PoissonSide {
  zero_gradient,  ///< walls, inflow, slip: the normal velocity is prescribed
  zero_value,     ///< outflow: phi = 0 on the face
  periodic,       ///< wrapped onto the opposite side (both sides of the axis)
};

/// Sides in the CFD's order: x_min, x_max, y_min, y_max, z_min, z_max (2D: the last two unused).
using PoissonSides = std::array<PoissonSide, 6>;

struct PoissonOptions {
  /// "boomeramg" (hypre), "gamg" (PETSc's smoothed aggregation) or "bjacobi" (block Jacobi, ICC(0)
  /// on each rank's block: no coarse grid, iterations grow with the grid).
  std::string preconditioner = "boomeramg";
  double relative_tolerance = 1e-10;  ///< of the residual's 2-norm
  int max_iterations = 2000;
  /// Ranks along x, y, z (0: PETSc chooses); their product must be the communicator's size.
  std::array<int, 3> ranks{0, 0, 0};
};

/// The cells a rank owns: [begin, begin + count) along each axis (2D: z is [0, 1)).
struct OwnedBlock {
  std::array<int, 3> begin{0, 0, 0};
  std::array<int, 3> count{0, 0, 0};
  std::size_t cells() const { return static_cast<std::size_t>(count[0]) * count[1] * count[2]; }
};

/// One solve's figures.
struct SolveReport {
  int iterations = 0;
  double residual = 0.0;  ///< final residual norm over the right-hand side's
  double seconds = 0.0;
  bool converged = false;
  std::string reason;     ///< PETSc's converged reason
};

class DistributedPoisson {
 public:
  /// Builds the decomposition and assembles the operator on `communicator` (collective). Throws
  /// std::invalid_argument naming the axis when it has fewer cells than ranks along it, when the
  /// ranks per axis do not multiply to the communicator's size, and when a periodic side is not
  /// matched by the opposite one.
  DistributedPoisson(const cfd::Grid& grid, const PoissonSides& sides, const PoissonOptions& options, MPI_Comm communicator);
  ~DistributedPoisson();
  DistributedPoisson(const DistributedPoisson&) = delete;
  DistributedPoisson& operator=(const DistributedPoisson&) = delete;

  const OwnedBlock& owned() const { return owned_; }
  /// Solves -L phi = rhs scaled as the operator (rhs already multiplied by the cell volumes), both
  /// over the owned block in x-fastest order. Collective.
  SolveReport solve(const std::vector<double>& rhs, std::vector<double>& phi);
  /// The whole field on rank 0 (x fastest; empty elsewhere) from every rank's owned values. Collective.
  std::vector<double> gather(const std::vector<double>& owned) const;
  /// Values each rank sends to its neighbours in one ghost exchange (one layer, the star stencil).
  long halo_values() const { return halo_values_; }
  int ranks() const { return ranks_; }
  std::array<int, 3> ranks_per_axis() const { return per_axis_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  OwnedBlock owned_;
  long halo_values_ = 0;
  int ranks_ = 1;
  std::array<int, 3> per_axis_{1, 1, 1};
};

/// The MPI and PETSc lifetime of a process: initializes both unless they are up already, and then
/// finalizes them at the end; PETSc's errors come back as codes (turned into exceptions), never an abort.
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const;
  int size() const;

 private:
  bool owner_ = false;  ///< this session initialized PETSc (and finalizes it)
};

}  // namespace overtake::parallel
