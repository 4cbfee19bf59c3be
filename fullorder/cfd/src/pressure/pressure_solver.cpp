// CHOLMOD wrapper for the pressure Poisson operator: the matrix is factorized once per grid
// (supernodal Cholesky with CHOLMOD's fill-reducing ordering) and the factor is reused by every
// step's solve. cholmod_solve2 reuses its workspace, so a solve allocates nothing after the first.
#include <chrono>

#include "flow_state.hpp"
#include "overtake/base/error.hpp"

namespace overtake::cfd {

CholeskySolver::~CholeskySolver() {
  if (!started_) return;
  cholmod_free_factor(&factor_, &common_);
  cholmod_free_dense(&b_, &common_);
  cholmod_free_dense(&x_, &common_);
  cholmod_free_dense(&y_, &common_);
  cholmod_free_dense(&e_, &common_);
  cholmod_finish(&common_);
}

void CholeskySolver::factorize(int n, const std::vector<int>& rows, const std::vector<int>& cols,
                               const std::vector<double>& values) {
  OVERTAKE_CHECK(!started_, "the pressure operator is factorized once");
  const auto t0 = std::chrono::steady_clock::now();
  cholmod_start(&common_);
  started_ = true;
  // Orderings to try (the one with the least fill wins): AMD, then nested dissection (METIS),
  // which on a 2D grid Laplacian gives O(n log n) fill against AMD's larger fill; measured in
  // docs/cfd.md.
  common_.nmethods = 2;
  common_.method[0].ordering = CHOLMOD_AMD;
  common_.method[1].ordering = CHOLMOD_METIS;
  common_.postorder = 1;
  n_ = n;
  cholmod_triplet* t = cholmod_allocate_triplet(static_cast<std::size_t>(n), static_cast<std::size_t>(n), values.size(), -1,
                                                CHOLMOD_REAL, &common_);
  OVERTAKE_CHECK(t != nullptr, "CHOLMOD could not allocate the pressure operator");
  auto* ti = static_cast<int*>(t->i);
  auto* tj = static_cast<int*>(t->j);
  auto* tx = static_cast<double*>(t->x);
  for (std::size_t k = 0; k < values.size(); ++k) {
    ti[k] = rows[k];
    tj[k] = cols[k];
    tx[k] = values[k];
  }
  t->nnz = values.size();
  cholmod_sparse* a = cholmod_triplet_to_sparse(t, values.size(), &common_);
  cholmod_free_triplet(&t, &common_);
  OVERTAKE_CHECK(a != nullptr, "CHOLMOD could not convert the pressure operator");
  factor_ = cholmod_analyze(a, &common_);
  OVERTAKE_CHECK(factor_ != nullptr && common_.status == CHOLMOD_OK, "CHOLMOD analysis of the pressure operator failed");
  const int ok = cholmod_factorize(a, factor_, &common_);
  const int status = common_.status;
  cholmod_free_sparse(&a, &common_);
  OVERTAKE_CHECK(ok && status == CHOLMOD_OK, "CHOLMOD could not factorize the pressure operator (not positive definite?)");
  factor_nonzeros = static_cast<long>(common_.lnz);
  b_ = cholmod_zeros(static_cast<std::size_t>(n), 1, CHOLMOD_REAL, &common_);
  OVERTAKE_CHECK(b_ != nullptr, "CHOLMOD could not allocate the right-hand side");
  factor_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void CholeskySolver::solve(std::vector<double>& bx) {
  const auto t0 = std::chrono::steady_clock::now();
  OVERTAKE_CHECK(static_cast<int>(bx.size()) == n_, "pressure right-hand side has the wrong size");
  std::copy(bx.begin(), bx.end(), static_cast<double*>(b_->x));
  const int ok = cholmod_solve2(CHOLMOD_A, factor_, b_, nullptr, &x_, nullptr, &y_, &e_, &common_);
  OVERTAKE_CHECK(ok && common_.status == CHOLMOD_OK, "CHOLMOD solve failed");
  const auto* x = static_cast<const double*>(x_->x);
  std::copy(x, x + n_, bx.begin());
  solve_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace overtake::cfd
