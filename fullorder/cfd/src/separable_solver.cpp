// The pressure operator solved by diagonalization (flow_state.hpp, SeparableSolver).
//
// The operator that pressure_corrector.cpp assembles for CHOLMOD, row by row scaled by the cell
// volume, is on a tensor-product grid exactly
//   K = D_x (x) M_y (x) M_z + M_x (x) D_y (x) M_z + M_x (x) M_y (x) D_z,
// because every face's coefficient is (its area) / (the centre gap across it) and the area is the
// product of the other two axes' cell sizes. The 1D generalized eigenproblems D_a s = lambda M_a s
// (dense, n_a of at most a few hundred) are solved once per grid; a solve is then three
// transforms, a division and three transforms back.
#include <chrono>
#include <utility>

#include <Eigen/Eigenvalues>

#include "flow_state.hpp"
#include "overtake/base/error.hpp"

namespace overtake::cfd {

namespace {
// Lines per block of a transform: blocks, not threads, fix the order of every sum.
constexpr int kBlock = 64;
}  // namespace

void SeparableSolver::factorize(std::vector<Eigen::MatrixXd> operators, std::vector<Eigen::VectorXd> sizes) {
  const auto t0 = std::chrono::steady_clock::now();
  OVERTAKE_CHECK(operators.size() == sizes.size() && (operators.size() == 2 || operators.size() == 3),
                 "a separable operator has two or three axes");
  n_.clear();
  s_.clear();
  std::vector<Eigen::VectorXd> lambda;
  for (std::size_t a = 0; a < operators.size(); ++a) {
    const Eigen::MatrixXd& d = operators[a];
    const Eigen::VectorXd root = sizes[a].cwiseSqrt().cwiseInverse();  // M^-1/2
    // M^-1/2 D M^-1/2 = W Lambda W^T, S = M^-1/2 W: S^T M S = I and S^T D S = Lambda.
    const Eigen::MatrixXd sym = root.asDiagonal() * d * root.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (sym + sym.transpose()));
    OVERTAKE_CHECK(eig.info() == Eigen::Success, "the pressure operator's 1D eigenproblem failed");
    n_.push_back(static_cast<int>(d.rows()));
    s_.push_back(root.asDiagonal() * eig.eigenvectors());
    lambda.push_back(eig.eigenvalues());
  }
  const int nx = n_[0], ny = n_[1], nz = n_.size() == 3 ? n_[2] : 1;
  const auto n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz);
  inverse_.resize(n);
  double smallest = 1e300, largest = 0.0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double sum = lambda[0][i] + lambda[1][j] + (n_.size() == 3 ? lambda[2][k] : 0.0);
        smallest = std::min(smallest, sum);
        largest = std::max(largest, sum);
        inverse_[static_cast<std::size_t>(i + nx * (j + ny * k))] = 1.0 / sum;
      }
  OVERTAKE_CHECK(smallest > 1e-12 * largest, "the separable pressure operator is singular (no Dirichlet side)");
  work_.assign(n, 0.0);
  swap_.assign(n, 0.0);
  factor_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void SeparableSolver::transform(std::size_t axis, bool forward) {
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>;
  using Stride = Eigen::OuterStride<>;
  const int nx = n_[0], ny = n_[1], nz = n_.size() == 3 ? n_[2] : 1;
  const Matrix& s = s_[axis];
  if (axis == 0) {
    // Columns of the (nx, ny nz) array: out = S^T in (forward) or S in.
    const int lines = ny * nz, blocks = (lines + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(static)
    for (int b = 0; b < blocks; ++b) {
      const int first = b * kBlock, count = std::min(kBlock, lines - first);
      Eigen::Map<const Matrix> in(work_.data() + static_cast<std::size_t>(first) * nx, nx, count);
      Eigen::Map<Matrix> out(swap_.data() + static_cast<std::size_t>(first) * nx, nx, count);
      if (forward) out.noalias() = s.transpose() * in;
      else out.noalias() = s * in;
    }
  } else if (axis == 1) {
    // Each z plane is an (nx, ny) array: out = in S (forward) or in S^T.
#pragma omp parallel for schedule(static)
    for (int k = 0; k < nz; ++k) {
      Eigen::Map<const Matrix> in(work_.data() + static_cast<std::size_t>(k) * nx * ny, nx, ny);
      Eigen::Map<Matrix> out(swap_.data() + static_cast<std::size_t>(k) * nx * ny, nx, ny);
      if (forward) out.noalias() = in * s;
      else out.noalias() = in * s.transpose();
    }
  } else {
    // The (nx ny, nz) array in blocks of rows: out = in S (forward) or in S^T.
    const int lines = nx * ny, blocks = (lines + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(static)
    for (int b = 0; b < blocks; ++b) {
      const int first = b * kBlock, count = std::min(kBlock, lines - first);
      Eigen::Map<const Matrix, 0, Stride> in(work_.data() + first, count, nz, Stride(lines));
      Eigen::Map<Matrix, 0, Stride> out(swap_.data() + first, count, nz, Stride(lines));
      if (forward) out.noalias() = in * s;
      else out.noalias() = in * s.transpose();
    }
  }
  std::swap(work_, swap_);
}

void SeparableSolver::solve(std::vector<double>& bx) {
  const auto t0 = std::chrono::steady_clock::now();
  OVERTAKE_CHECK(bx.size() == work_.size(), "pressure right-hand side has the wrong size");
  std::copy(bx.begin(), bx.end(), work_.begin());
  for (std::size_t a = 0; a < n_.size(); ++a) transform(a, true);
  const auto n = static_cast<std::ptrdiff_t>(work_.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t c = 0; c < n; ++c) work_[static_cast<std::size_t>(c)] *= inverse_[static_cast<std::size_t>(c)];
  for (std::size_t a = n_.size(); a-- > 0;) transform(a, false);
  std::copy(work_.begin(), work_.end(), bx.begin());
  solve_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace overtake::cfd
