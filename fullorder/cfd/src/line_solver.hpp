// Tridiagonal line solves shared by the ADI sweeps (momentum/implicit_diffusion.cpp, turbulence/rng_k_epsilon.cpp).
// Internal header.
#pragma once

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

}  // namespace overtake::cfd
