// The pressure operator solved by diagonalization (flow_state.hpp, SeparableSolver).
//
// The operator that pressure_corrector.cpp assembles for CHOLMOD, row by row scaled by the cell
// volume, is on a tensor-product grid exactly
//   K = D_x (x) M_y (x) M_z + M_x (x) D_y (x) M_z + M_x (x) M_y (x) D_z,
// because every face's coefficient is (its area) / (the centre gap across it) and the area is the
// product of the other two axes' cell sizes. The 1D generalized eigenproblems D_a s = lambda M_a s
// (dense, n_a of at most a few hundred) are solved once per grid; a solve is then three
// transforms, a division and three transforms back. With lines along x, x is not transformed:
// each mode of the y (and z) transforms is a tridiagonal system along x, eliminated with the
// factors of the set-up.
// Across ranks (each a slab of x), the transforms are the slab's alone and the elimination along x
// passes each mode's last value to the next rank (forward) and its first back to the previous one,
// chunk by chunk (solve_lines_across).
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <utility>

#include <Eigen/Eigenvalues>

#include "flow_state.hpp"
#include "overtake/cfd/row_product.hpp"
#include "overtake/base/error.hpp"

namespace overtake::cfd {

namespace {
// Lines per block of a transform: blocks, not threads, share out the work.
constexpr int kBlock = 64;
// Chunks of modes of the elimination across ranks: a rank works on one chunk while its neighbour
// works on another.
constexpr int kChunks = 32;
constexpr int kForwardTag = 101, kBackwardTag = 102;
}  // namespace

void SeparableSolver::factorize(std::vector<Eigen::MatrixXd> operators, std::vector<Eigen::VectorXd> sizes, bool lines_along_x, Slab x_slab,
                                Communicator* communicator) {
  const auto t0 = std::chrono::steady_clock::now();
  OVERTAKE_CHECK(operators.size() == sizes.size() && (operators.size() == 2 || operators.size() == 3),
                 "a separable operator has two or three axes");
  nx_global_ = static_cast<int>(operators[0].rows());
  communicator_ = communicator != nullptr && communicator->size() > 1 ? communicator : nullptr;
  slab_ = x_slab.cells() > 0 ? x_slab : Slab{0, nx_global_};
  OVERTAKE_CHECK(slab_.begin >= 0 && slab_.end <= nx_global_, "the slab of x lies outside the grid");
  if (slab_.cells() != nx_global_ && communicator_ == nullptr)
    throw std::invalid_argument("a slab of x needs the communicator of the ranks that hold the others");
  if (communicator_ != nullptr && !lines_along_x)
    throw std::invalid_argument("the pressure solve across ranks needs lines along x (x not periodic)");
  n_.clear();
  s_.clear();
  s_rows_.clear();
  lines_ = lines_along_x;
  std::vector<Eigen::VectorXd> lambda;
  for (std::size_t a = 0; a < operators.size(); ++a) {
    const Eigen::MatrixXd& d = operators[a];
    n_.push_back(static_cast<int>(d.rows()));
    if (a == 0 && lines_) {  // solved along its lines, not transformed
      s_.emplace_back();
      s_rows_.emplace_back();
      lambda.emplace_back();
      continue;
    }
    const Eigen::VectorXd root = sizes[a].cwiseSqrt().cwiseInverse();  // M^-1/2
    // M^-1/2 D M^-1/2 = W Lambda W^T, S = M^-1/2 W: S^T M S = I and S^T D S = Lambda.
    const Eigen::MatrixXd sym = root.asDiagonal() * d * root.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (sym + sym.transpose()));
    OVERTAKE_CHECK(eig.info() == Eigen::Success, "the pressure operator's 1D eigenproblem failed");
    s_.push_back(root.asDiagonal() * eig.eigenvectors());
    s_rows_.emplace_back(s_.back());
    lambda.push_back(eig.eigenvalues());
  }
  if (lines_) n_[0] = slab_.cells();
  const int nx = n_[0], ny = n_[1], nz = n_.size() == 3 ? n_[2] : 1;
  const auto n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz);
  if (lines_) {
    // Mode m = j + ny k: (D_x + mu M_x) with mu = lambda_y[j] + lambda_z[k], eliminated from
    // i = 0: l_i = D(i, i-1) / d_(i-1), d_i = D(i, i) + mu h_i - l_i D(i-1, i).
    // Every rank eliminates the whole of x (a few flops per cell) and keeps its slab's factors.
    const Eigen::MatrixXd& d = operators[0];
    const Eigen::VectorXd& h = sizes[0];
    const int nxg = nx_global_, i0 = slab_.begin;
    for (int i = 0; i < nxg; ++i)
      for (int j = 0; j < nxg; ++j)
        OVERTAKE_CHECK(std::abs(i - j) <= 1 || d(i, j) == 0.0, "lines along x need a tridiagonal x operator (x not periodic)");
    upper_.assign(static_cast<std::size_t>(nx), 0.0);
    for (int i = i0; i < slab_.end && i + 1 < nxg; ++i) upper_[static_cast<std::size_t>(i - i0)] = d(i, i + 1);
    lower_.assign(n, 0.0);
    pivot_.assign(n, 0.0);
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j) {
        const double mu = lambda[1][j] + (nz > 1 ? lambda[2][k] : 0.0);
        const std::size_t m = static_cast<std::size_t>(j + ny * k) * static_cast<std::size_t>(nx);
        double previous = 0.0;
        for (int i = 0; i < slab_.end; ++i) {
          const double diagonal = d(i, i) + mu * h[i];
          const double l = i == 0 ? 0.0 : d(i, i - 1) / previous;
          const double eliminated = diagonal - (i == 0 ? 0.0 : l * d(i - 1, i));
          OVERTAKE_CHECK(eliminated > 1e-12 * diagonal, "the separable pressure operator is singular (no Dirichlet side)");
          if (i >= i0) {
            lower_[m + static_cast<std::size_t>(i - i0)] = l;
            pivot_[m + static_cast<std::size_t>(i - i0)] = 1.0 / eliminated;
          }
          previous = eliminated;
        }
      }
    inverse_.clear();
  } else {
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
  }
  work_.assign(n, 0.0);
  swap_.assign(n, 0.0);
  factor_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void SeparableSolver::transform(std::size_t axis, bool forward) {
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>;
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
  } else {
    // Axis 1: each z plane an (nx, ny) array, taken in blocks of rows. Axis 2: the (nx ny, nz)
    // array in blocks of rows. out = in S (forward) or in S^T.
    const int n = n_[axis];
    const int rows = axis == 1 ? nx : nx * ny, planes = axis == 1 ? nz : 1;
    const std::ptrdiff_t ld = rows;
    const double* b = forward ? s_rows_[axis].data() : s.data();  // (S or S^T), row-major
    const int row_blocks = (rows + kBlock - 1) / kBlock, blocks = planes * row_blocks;
#pragma omp parallel for schedule(static)
    for (int bl = 0; bl < blocks; ++bl) {
      const int k = bl / row_blocks, first = (bl % row_blocks) * kBlock, count = std::min(kBlock, rows - first);
      const std::size_t offset = static_cast<std::size_t>(k) * static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) +
                                 static_cast<std::size_t>(first);
      multiply_rows(work_.data() + offset, ld, count, n, b, n, swap_.data() + offset, ld);
    }
  }
  std::swap(work_, swap_);
}

void SeparableSolver::solve_lines() {
  const int nx = n_[0], modes = n_[1] * (n_.size() == 3 ? n_[2] : 1);
#pragma omp parallel for schedule(static)
  for (int m = 0; m < modes; ++m) {
    const std::size_t first = static_cast<std::size_t>(m) * static_cast<std::size_t>(nx);
    double* x = work_.data() + first;
    const double* l = lower_.data() + first;
    const double* p = pivot_.data() + first;
    for (int i = 1; i < nx; ++i) x[i] -= l[i] * x[i - 1];
    x[nx - 1] *= p[nx - 1];
    for (int i = nx - 2; i >= 0; --i) x[i] = (x[i] - upper_[static_cast<std::size_t>(i)] * x[i + 1]) * p[i];
  }
}

void SeparableSolver::solve_lines_across() {
  // Rank r's slab of every mode's line continues rank r - 1's: the forward elimination takes the
  // last value rank r - 1 eliminated, the back substitution the first value rank r + 1 solved.
  Communicator& comm = *communicator_;
  const int rank = comm.rank(), last = comm.size() - 1;
  const int nx = n_[0], modes = n_[1] * (n_.size() == 3 ? n_[2] : 1);
  const int chunks = std::min(modes, kChunks);
  const auto chunk_begin = [&](int c) { return static_cast<int>(static_cast<long>(modes) * c / chunks); };
  std::vector<double>& edge = edge_;
  edge.resize(static_cast<std::size_t>(modes / chunks + 1));
  const auto line = [&](int m) { return static_cast<std::size_t>(m) * static_cast<std::size_t>(nx); };
  for (int c = 0; c < chunks; ++c) {
    const int m0 = chunk_begin(c), m1 = chunk_begin(c + 1);
    const auto count = static_cast<std::size_t>(m1 - m0);
    if (rank > 0) comm.receive(rank - 1, kForwardTag, edge.data(), count);
#pragma omp parallel for schedule(static)
    for (int m = m0; m < m1; ++m) {
      double* x = work_.data() + line(m);
      const double* l = lower_.data() + line(m);
      if (rank > 0) x[0] -= l[0] * edge[static_cast<std::size_t>(m - m0)];
      for (int i = 1; i < nx; ++i) x[i] -= l[i] * x[i - 1];
    }
    if (rank < last) {
      for (int m = m0; m < m1; ++m) edge[static_cast<std::size_t>(m - m0)] = work_[line(m) + static_cast<std::size_t>(nx - 1)];
      comm.send(rank + 1, kForwardTag, edge.data(), count);
    }
  }
  for (int c = 0; c < chunks; ++c) {
    const int m0 = chunk_begin(c), m1 = chunk_begin(c + 1);
    const auto count = static_cast<std::size_t>(m1 - m0);
    if (rank < last) comm.receive(rank + 1, kBackwardTag, edge.data(), count);
#pragma omp parallel for schedule(static)
    for (int m = m0; m < m1; ++m) {
      double* x = work_.data() + line(m);
      const double* p = pivot_.data() + line(m);
      if (rank < last) x[nx - 1] = (x[nx - 1] - upper_[static_cast<std::size_t>(nx - 1)] * edge[static_cast<std::size_t>(m - m0)]) * p[nx - 1];
      else x[nx - 1] *= p[nx - 1];
      for (int i = nx - 2; i >= 0; --i) x[i] = (x[i] - upper_[static_cast<std::size_t>(i)] * x[i + 1]) * p[i];
    }
    if (rank > 0) {
      for (int m = m0; m < m1; ++m) edge[static_cast<std::size_t>(m - m0)] = work_[line(m)];
      comm.send(rank - 1, kBackwardTag, edge.data(), count);
    }
  }
}

void SeparableSolver::solve(std::vector<double>& bx) {
  const auto t0 = std::chrono::steady_clock::now();
  OVERTAKE_CHECK(bx.size() == work_.size(), "pressure right-hand side has the wrong size");
  std::copy(bx.begin(), bx.end(), work_.begin());
  const std::size_t first = lines_ ? 1 : 0;  // the axes transformed
  for (std::size_t a = first; a < n_.size(); ++a) transform(a, true);
  if (communicator_ != nullptr) {
    solve_lines_across();
  } else if (lines_) {
    solve_lines();
  } else {
    const auto n = static_cast<std::ptrdiff_t>(work_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t c = 0; c < n; ++c) work_[static_cast<std::size_t>(c)] *= inverse_[static_cast<std::size_t>(c)];
  }
  for (std::size_t a = n_.size(); a-- > first;) transform(a, false);
  std::copy(work_.begin(), work_.end(), bx.begin());
  solve_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace overtake::cfd
