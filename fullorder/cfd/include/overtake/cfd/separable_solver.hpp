// The flow solver's direct pressure solver on tensor-product grids (pressure/separable_solver.cpp),
// on one process or across ranks that each own a slab of x. Public so that the MPI module's tests
// and benchmarks can check it across ranks against one rank.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "overtake/cfd/communicator.hpp"
#include "overtake/cfd/flow_solver.hpp"
#include "overtake/cfd/grid.hpp"

namespace overtake::cfd {

/// The pressure operator of a tensor-product grid, K = sum over the axes a of D_a (x) M_b (x) M_c
/// (D_a the 1D operator of axis a: area over centre gap, M_b the diagonal of cell sizes), solved
/// directly by diagonalization: with S_a the M_a-orthonormal eigenvectors of D_a (D_a S_a =
/// M_a S_a Lambda_a, S_a^T M_a S_a = I), K^-1 = (S_x (x) S_y (x) S_z) diag(1 / (lambda_x +
/// lambda_y + lambda_z)) (S_x^T (x) S_y^T (x) S_z^T). Each transform is a dense product along one
/// axis of the cell array (i fastest), every element summed in one fixed order (row_product.hpp),
/// so that the result depends neither on the number of threads nor on how the lines are shared
/// out. Cost per solve: 4 n (n_x + n_y + n_z) flops.
///
/// With `lines_along_x` (x not periodic) only y and z are transformed: in their eigenbasis every
/// mode m is the tridiagonal system (D_x + mu_m M_x) p_m = b_m, mu_m = lambda_y + lambda_z, solved
/// by elimination along x with factors kept from the set-up (the matrix decomposition method,
/// Buzbee, Golub & Nielson 1970, SIAM J. Numer. Anal. 7, 627). Cost per solve: 4 n (n_y + n_z)
/// flops plus 5 n for the lines; on the reference overtaking grid (942 x 296) a quarter of the
/// full diagonalization's.
///
/// Across ranks (lines along x only): each rank holds the cells of its slab of x (all of y and z)
/// and transforms them alone; the elimination along x runs through the ranks in order, forward
/// from rank 0 and back from the last, in chunks of modes so that the ranks work on different
/// chunks at once (a pipeline). Every value is computed with the operations of one rank in the
/// same order: the solution is the one-rank solution's slab bit for bit.
class SeparableSolver {
 public:
  /// The 1D operators (symmetric, n_a x n_a) and cell sizes of each axis (one or two axes in 2D:
  /// z absent). Every sum of eigenvalues must be positive (a Dirichlet side somewhere). With
  /// `lines_along_x`, the x operator must be tridiagonal (not periodic). With a communicator of
  /// more than one rank, this rank owns the cells of `x_slab` (lines along x only; an empty slab:
  /// all of x); the communicator must outlive the solver.
  void factorize(std::vector<Eigen::MatrixXd> operators, std::vector<Eigen::VectorXd> sizes, bool lines_along_x, Slab x_slab = {},
                 Communicator* communicator = nullptr);
  /// Solves K x = b in place: bx holds this rank's cells, x fastest ((k n_y + j) n_slab + i - begin).
  void solve(std::vector<double>& bx);
  Slab x_slab() const { return slab_; }
  double factor_seconds = 0.0;
  double solve_seconds = 0.0;

 private:
  void transform(std::size_t axis, bool forward);  // work_ -> work_
  void solve_lines();                              // work_ in place: every mode's tridiagonal system along x
  void solve_lines_across();                       // the same through the ranks' slabs in order
  std::vector<int> n_;               // cells per axis on this rank (x: the slab's)
  Slab slab_;                        // this rank's cells of x
  int nx_global_ = 0;
  Communicator* communicator_ = nullptr;
  std::vector<Eigen::MatrixXd> s_;   // S_a (axis 0's left empty with lines_along_x)
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> s_rows_;  // S_a row-major
  std::vector<double> inverse_;      // 1 / (sum of eigenvalues), per cell (full diagonalization)
  bool lines_ = false;
  std::vector<double> upper_;        // lines: D_x(i, i + 1) for the slab's i, shared by every mode
  std::vector<double> lower_;        // lines: per mode and cell of the slab, the elimination multiplier l_i
  std::vector<double> pivot_;        // lines: per mode and cell of the slab, 1 / (the eliminated diagonal)
  std::vector<double> work_, swap_;
  std::vector<double> edge_;         // across ranks: one chunk's values from or to a neighbour
};

/// The flow solver's pressure operator on `grid` in the separable solver's terms: each axis's 1D
/// operator (area over centre gap between neighbours, the outflow side's half cell, the periodic
/// wrap) and cell sizes; lines along x unless x is periodic. `bc` in pressure_operator's order
/// (x_min, x_max, y_min, y_max, z_min, z_max). Throws std::invalid_argument without an outflow
/// side (the operator would be singular) or with one in z.
struct SeparableOperators {
  std::vector<Eigen::MatrixXd> operators;
  std::vector<Eigen::VectorXd> sizes;
  bool lines_along_x = true;
};
SeparableOperators separable_operators(const Grid& grid, const std::array<BoundaryKind, 6>& bc);

}  // namespace overtake::cfd
