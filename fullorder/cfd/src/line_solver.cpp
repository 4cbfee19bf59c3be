// thomas_batch (line_solver.hpp): the kLineBatch lanes of each row are independent, so they are
// one vector operation each; the function is compiled for AVX-512, AVX2 and the baseline, and
// the loader picks the widest the processor runs. Compiled with -ffp-contract=off
// (CMakeLists.txt): every lane rounds exactly as thomas() does.
#include "line_solver.hpp"

namespace overtake::cfd {

namespace {
// One row of the batch's lanes (kLineBatch doubles), loaded and stored unaligned. It never crosses
// a call, so -Wpsabi's notes on passing such vectors do not apply.
#pragma GCC diagnostic ignored "-Wpsabi"
typedef double Lanes __attribute__((vector_size(kLineBatch * sizeof(double)), aligned(sizeof(double)), may_alias));
inline Lanes load(const double* p) { return *reinterpret_cast<const Lanes*>(p); }
inline void store(double* p, Lanes v) { *reinterpret_cast<Lanes*>(p) = v; }
}  // namespace

// The one-process sweep, both passes in one (the last row's solution stays in a register): the
// hot path of every ADI sweep. thomas_batch_forward and thomas_batch_backward below are its two
// passes apart, for lines across ranks.
OVERTAKE_CFD_LINE_CLONES void thomas_batch(int m, const double* a, double* b, double* c, double* d) {
  constexpr int W = kLineBatch;
  Lanes cp = load(c) / load(b), dp = load(d) / load(b);
  store(c, cp);
  store(d, dp);
  for (int k = 1; k < m; ++k) {
    const Lanes ak = load(a + k * W);
    const Lanes denom = load(b + k * W) - ak * cp;
    cp = load(c + k * W) / denom;
    dp = (load(d + k * W) - ak * dp) / denom;
    store(c + k * W, cp);
    store(d + k * W, dp);
  }
  Lanes next = dp;  // row m - 1's solution
  for (int k = m - 2; k >= 0; --k) {
    next = load(d + k * W) - load(c + k * W) * next;
    store(d + k * W, next);
  }
}

OVERTAKE_CFD_LINE_CLONES void thomas_batch_forward(int m, const double* a, const double* b, double* c, double* d, const double* c_in,
                                                  const double* d_in) {
  constexpr int W = kLineBatch;
  Lanes cp, dp;
  int k = 0;
  if (c_in == nullptr) {  // the lines' first rows: thomas()'s first step
    cp = load(c) / load(b);
    dp = load(d) / load(b);
    store(c, cp);
    store(d, dp);
    k = 1;
  } else {
    cp = load(c_in);
    dp = load(d_in);
  }
  for (; k < m; ++k) {
    const Lanes ak = load(a + k * W);
    const Lanes denom = load(b + k * W) - ak * cp;
    cp = load(c + k * W) / denom;
    dp = (load(d + k * W) - ak * dp) / denom;
    store(c + k * W, cp);
    store(d + k * W, dp);
  }
}

OVERTAKE_CFD_LINE_CLONES void thomas_batch_backward(int m, const double* c, double* d, const double* x_in) {
  constexpr int W = kLineBatch;
  int k = m - 1;
  Lanes next;
  if (x_in == nullptr) {  // the lines' last rows: their eliminated value is their solution
    next = load(d + k * W);
    --k;
  } else {
    next = load(x_in);
  }
  for (; k >= 0; --k) {
    next = load(d + k * W) - load(c + k * W) * next;
    store(d + k * W, next);
  }
}

}  // namespace overtake::cfd
