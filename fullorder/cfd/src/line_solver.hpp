// Tridiagonal line solves shared by the ADI sweeps (momentum/implicit_diffusion.cpp, turbulence/rng_k_epsilon.cpp).
// Internal header.
#pragma once

#include <cstddef>
#include <vector>

namespace overtake::cfd {

/// Solves a_k x_{k-1} + b_k x_k + c_k x_{k+1} = d_k, k in [0, m), in place in d (a_0 and
/// c_{m-1} unused; c is overwritten as scratch). The Thomas algorithm: the systems here are
/// diagonally dominant (1 + the diffusion coefficients on the diagonal), so no pivoting.
inline void thomas(int m, const double* a, double* b, double* c, double* d) {
  c[0] /= b[0];
  d[0] /= b[0];
  for (int k = 1; k < m; ++k) {
    const double denom = b[k] - a[k] * c[k - 1];
    c[k] /= denom;
    d[k] = (d[k] - a[k] * d[k - 1]) / denom;
  }
  for (int k = m - 2; k >= 0; --k) d[k] -= c[k] * d[k + 1];
}

/// Lines solved together by thomas_batch: the y lines of a plane, whose elements lie along x, are
/// taken kLineBatch neighbours at a time, so that each element's values are read contiguously and
/// the lines' dependency chains (a division per row) overlap.
inline constexpr int kLineBatch = 8;

/// kLineBatch systems at once, interleaved: row k of line l at [k * kLineBatch + l]. Each line
/// goes through exactly the operations of thomas() in the same order, so the results are the
/// same to the bit; a line that is not wanted can be an identity row set (a = c = 0, b = 1). The
/// lanes advance together in the widest vectors the processor has (line_solver.cpp); a, b, c and
/// d must not overlap.
void thomas_batch(int m, const double* a, double* b, double* c, double* d);

/// thomas_batch's two passes apart, for lines whose rows are shared among ranks in order (each a
/// slab of the rows): the forward elimination of this rank's m rows from the previous rank's last
/// eliminated row (c_in, d_in: one value per lane), or from the lines' first row where c_in is
/// null; then, once the next rank has solved its rows, the back substitution from its first
/// solution (x_in, per lane), or from this rank's last row where x_in is null (the lines' end).
/// Each lane goes through thomas()'s operations for its rows in thomas()'s order, so the ranks'
/// solutions together are the one-rank solution to the bit.
void thomas_batch_forward(int m, const double* a, const double* b, double* c, double* d, const double* c_in, const double* d_in);
void thomas_batch_backward(int m, const double* c, double* d, const double* x_in);

/// The four interleaved arrays of one thread's batch (State::batch_scratch, rows of length m).
struct LineBatch {
  double *a, *b, *c, *d;
  LineBatch(std::vector<double>& scratch, int thread, int m) {
    const std::size_t block = static_cast<std::size_t>(kLineBatch) * static_cast<std::size_t>(m);
    double* s = scratch.data() + static_cast<std::size_t>(thread) * 4 * block;
    a = s;
    b = s + block;
    c = s + 2 * block;
    d = s + 3 * block;
  }
};

/// The instruction sets a line sweep is compiled for (on its definition, with its row and store
/// functions inlined): the loader picks the widest the processor runs. The cfd module is compiled
/// with -ffp-contract=off, so that every clone rounds as the baseline does.
/// Elsewhere than x86-64 the baseline build alone.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define OVERTAKE_CFD_LINE_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define OVERTAKE_CFD_LINE_CLONES
#endif

/// Assembles up to kLineBatch lines of n rows into L: `row(q, l, a, b, c, d)` sets row q of lane l
/// for the lanes `lane` marks; the others are identity rows. With every lane marked, each row's
/// lanes are assembled in one pass over l, which the compiler turns into vector operations (row
/// must then have no side effects between lanes). Returns whether every lane is marked.
template <class Row>
[[gnu::always_inline]] inline bool assemble_line_batch(LineBatch& L, int n, const bool* lane, Row&& row) {
  constexpr int W = kLineBatch;
  bool full = true;
  for (int l = 0; l < W; ++l) full = full && lane[l];
  for (int q = 0; q < n; ++q) {
    double* a = L.a + q * W;
    double* b = L.b + q * W;
    double* c = L.c + q * W;
    double* d = L.d + q * W;
    if (full) {
      double ra[W], rb[W], rc[W], rd[W];  // locals: no aliasing with the fields the row reads
      for (int l = 0; l < W; ++l) row(q, l, ra[l], rb[l], rc[l], rd[l]);
      for (int l = 0; l < W; ++l) {
        a[l] = ra[l];
        b[l] = rb[l];
        c[l] = rc[l];
        d[l] = rd[l];
      }
      continue;
    }
    for (int l = 0; l < W; ++l) {
      if (!lane[l]) {
        a[l] = c[l] = d[l] = 0.0;
        b[l] = 1.0;
        continue;
      }
      row(q, l, a[l], b[l], c[l], d[l]);
    }
  }
  return full;
}

/// Solves up to kLineBatch lines of n rows together: assemble_line_batch, then `ends(L)` adjusts
/// the end rows (ghosts, a periodic wrap) of the assembled batch, and `store(q, l, x)` takes each
/// marked lane's solution. The arithmetic of each line is thomas()'s.
template <class Row, class Ends, class Store>
[[gnu::always_inline]] inline void solve_line_batch(LineBatch& L, int n, const bool* lane, Row&& row, Ends&& ends, Store&& store) {
  constexpr int W = kLineBatch;
  const bool full = assemble_line_batch(L, n, lane, row);
  ends(L);
  thomas_batch(n, L.a, L.b, L.c, L.d);
  if (full) {
    for (int q = 0; q < n; ++q)
      for (int l = 0; l < W; ++l) store(q, l, L.d[q * W + l]);
    return;
  }
  for (int l = 0; l < W; ++l)
    if (lane[l])
      for (int q = 0; q < n; ++q) store(q, l, L.d[q * W + l]);
}

/// The end-row ghost rule of non-periodic lines for the marked lanes: b_0 += lo a_0 and
/// b_(n-1) += hi c_(n-1) (lo, hi: -1 mirrors a Dirichlet value, +1 copies, 0 leaves it out).
[[gnu::always_inline]] inline void line_batch_ghosts(LineBatch& L, int n, const bool* lane, double lo, double hi) {
  for (int l = 0; l < kLineBatch; ++l) {
    if (!lane[l]) continue;
    L.b[l] += lo * L.a[l];
    L.b[(n - 1) * kLineBatch + l] += hi * L.c[(n - 1) * kLineBatch + l];
  }
}

}  // namespace overtake::cfd
