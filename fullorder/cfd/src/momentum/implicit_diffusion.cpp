// Implicit diffusion by approximate factorization (ADI, Douglas & Gunn 1964) in delta form.
//
// The viscous term is implicit in the momentum predictor and corrector:
//   (I - b D) (u* - u^n) = r,   r = base - u^n + b (C + D u^n - grad p^n),   b = beta dt
// with D = Dx + Dy the variable-viscosity diffusion operator (nu_eff = nu + nu_t at cell
// centres) and C the convection of the pass. (I - b D) is replaced by (I - b Dx)(I - b Dy): one
// tridiagonal solve per grid line in x, then in y. The factorization error b^2 Dx Dy (u* - u^n)
// is O(dt^3) per step, so the scheme stays second order, and it is unconditionally stable for
// diffusion: the time step is then limited by convection alone. Periodic lines use the cyclic
// Thomas algorithm (Sherman-Morrison). Boundary rows: Dirichlet faces keep delta = 0; a Dirichlet
// tangential ghost (inflow) mirrors delta (delta_g = -delta_1), the others copy it.
// 3D: (I - b Dx)(I - b Dy)(I - b Dz), with a third sweep along z and the w lattice; the
// factorization error stays O(dt^3) per step.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "flow_state.hpp"
#include "line_solver.hpp"
#include "lines_across.hpp"

namespace overtake::cfd {

namespace {


// Cyclic tridiagonal: a_0 couples x_{m-1}, c_{m-1} couples x_0. Sherman-Morrison on the Thomas
// solve; scratch u (size m) and copies of b, c.
void cyclic_thomas(int m, double* a, double* b, double* c, double* d, double* u, double* bb, double* cc) {
  const double alpha = c[m - 1], beta = a[0];
  const double gamma = -b[0];
  for (int k = 0; k < m; ++k) {
    bb[k] = b[k];
    cc[k] = c[k];
  }
  bb[0] = b[0] - gamma;
  bb[m - 1] = b[m - 1] - alpha * beta / gamma;
  thomas(m, a, bb, cc, d);
  for (int k = 0; k < m; ++k) {
    u[k] = 0.0;
    bb[k] = b[k];
    cc[k] = c[k];
  }
  u[0] = gamma;
  u[m - 1] = alpha;
  bb[0] = b[0] - gamma;
  bb[m - 1] = b[m - 1] - alpha * beta / gamma;
  thomas(m, a, bb, cc, u);
  const double fact = (d[0] + beta * d[m - 1] / gamma) / (1.0 + u[0] + beta * u[m - 1] / gamma);
  for (int k = 0; k < m; ++k) d[k] -= fact * u[k];
}

}  // namespace

void FlowSolver::State::prepare_scratch() {
  const int threads = std::max(1, omp_get_max_threads());
  const int m = std::max({nx, ny, nz}) + 2;
  line_length = m;
  scratch.assign(static_cast<std::size_t>(threads) * 7 * static_cast<std::size_t>(m), 0.0);
  batch_scratch.assign(static_cast<std::size_t>(threads) * 4 * kLineBatch * static_cast<std::size_t>(m), 0.0);
  row_scratch.assign(static_cast<std::size_t>(threads) * kRowScratch * static_cast<std::size_t>(m), 0.0);
}

namespace {

// D u^n on row j of plane k of the u lattice (the solved x-faces [lo, hi)) into du, one vector pass
// (the row's y and z spacings, which every face of the row shares, in locals).
template <bool ThreeD>
[[gnu::always_inline]] inline void u_diffusion_row(const FlowSolver::State& s, const PaddedField& uu, PaddedField& du, int j, int k, int lo, int hi) {
  const PaddedAxis &ax = s.ax, &ay = s.ay, &Z = s.az;
  const double dy = ay.size(j);
  const double dn = ay.centre(j + 1) - ay.centre(j), ds = ay.centre(j) - ay.centre(j - 1);
  const double dt = ThreeD ? Z.centre(k + 1) - Z.centre(k) : 0.0, db = ThreeD ? Z.centre(k) - Z.centre(k - 1) : 0.0, dz = Z.size(k);
#pragma omp simd
  for (int i = lo; i < hi; ++i) {
    const double dxu = ax.centre(i) - ax.centre(i - 1);
    const double fe = s.nu_eff(i, j, k) * (uu(i + 1, j, k) - uu(i, j, k)) / (ax.face(i + 1) - ax.face(i));
    const double fw = s.nu_eff(i - 1, j, k) * (uu(i, j, k) - uu(i - 1, j, k)) / (ax.face(i) - ax.face(i - 1));
    const double fn = s.viscosity_xy(i, j + 1, k) * (uu(i, j + 1, k) - uu(i, j, k)) / dn;
    const double fs = s.viscosity_xy(i, j, k) * (uu(i, j, k) - uu(i, j - 1, k)) / ds;
    double d = (fe - fw) / dxu + (fn - fs) / dy;
    if constexpr (ThreeD) {
      const double ft = s.viscosity_xz(i, j, k + 1) * (uu(i, j, k + 1) - uu(i, j, k)) / dt;
      const double fb = s.viscosity_xz(i, j, k) * (uu(i, j, k) - uu(i, j, k - 1)) / db;
      d += (ft - fb) / dz;
    }
    du(i, j, k) = d;
  }
}

// D v^n on the solved y-face row j of plane k (cells i in [lo, hi)) into dv.
template <bool ThreeD>
[[gnu::always_inline]] inline void v_diffusion_row(const FlowSolver::State& s, const PaddedField& vv, PaddedField& dv, int j, int k, int lo, int hi) {
  const PaddedAxis &ax = s.ax, &ay = s.ay, &Z = s.az;
  const double dyv = ay.centre(j) - ay.centre(j - 1);
  const double dn = ay.face(j + 1) - ay.face(j), ds = ay.face(j) - ay.face(j - 1);
  const double dt = ThreeD ? Z.centre(k + 1) - Z.centre(k) : 0.0, db = ThreeD ? Z.centre(k) - Z.centre(k - 1) : 0.0, dz = Z.size(k);
#pragma omp simd
  for (int i = lo; i < hi; ++i) {
    const double dx = ax.size(i);
    const double fn = s.nu_eff(i, j, k) * (vv(i, j + 1, k) - vv(i, j, k)) / dn;
    const double fs = s.nu_eff(i, j - 1, k) * (vv(i, j, k) - vv(i, j - 1, k)) / ds;
    const double fe = s.viscosity_xy(i + 1, j, k) * (vv(i + 1, j, k) - vv(i, j, k)) / (ax.centre(i + 1) - ax.centre(i));
    const double fw = s.viscosity_xy(i, j, k) * (vv(i, j, k) - vv(i - 1, j, k)) / (ax.centre(i) - ax.centre(i - 1));
    double d = (fn - fs) / dyv + (fe - fw) / dx;
    if constexpr (ThreeD) {
      const double ft = s.viscosity_yz(i, j, k + 1) * (vv(i, j, k + 1) - vv(i, j, k)) / dt;
      const double fb = s.viscosity_yz(i, j, k) * (vv(i, j, k) - vv(i, j, k - 1)) / db;
      d += (ft - fb) / dz;
    }
    dv(i, j, k) = d;
  }
}

// D w^n on the solved z-face row j of plane k (cells i in [lo, hi)) into dw (3D).
[[gnu::always_inline]] inline void w_diffusion_row(const FlowSolver::State& s, const PaddedField& ww, PaddedField& dw, int j, int k, int lo, int hi) {
  const PaddedAxis &ax = s.ax, &ay = s.ay, &Z = s.az;
  const double dzw = Z.centre(k) - Z.centre(k - 1);
  const double dy = ay.size(j);
  const double dt = Z.face(k + 1) - Z.face(k), db = Z.face(k) - Z.face(k - 1);
  const double dn = ay.centre(j + 1) - ay.centre(j), ds = ay.centre(j) - ay.centre(j - 1);
#pragma omp simd
  for (int i = lo; i < hi; ++i) {
    const double dx = ax.size(i);
    const double ft = s.nu_eff(i, j, k) * (ww(i, j, k + 1) - ww(i, j, k)) / dt;
    const double fb = s.nu_eff(i, j, k - 1) * (ww(i, j, k) - ww(i, j, k - 1)) / db;
    const double fe = s.viscosity_xz(i + 1, j, k) * (ww(i + 1, j, k) - ww(i, j, k)) / (ax.centre(i + 1) - ax.centre(i));
    const double fw = s.viscosity_xz(i, j, k) * (ww(i, j, k) - ww(i - 1, j, k)) / (ax.centre(i) - ax.centre(i - 1));
    const double fn = s.viscosity_yz(i, j + 1, k) * (ww(i, j + 1, k) - ww(i, j, k)) / dn;
    const double fs = s.viscosity_yz(i, j, k) * (ww(i, j, k) - ww(i, j - 1, k)) / ds;
    dw(i, j, k) = (ft - fb) / dzw + (fe - fw) / dx + (fn - fs) / dy;
  }
}

}  // namespace

OVERTAKE_CFD_LINE_CLONES void FlowSolver::State::diffusion_terms(PaddedField& uu, PaddedField& vv, PaddedField& ww) {
  // D u^n on the u, v (and w) lattices, into du / dv / dw (ghosts of the fields and nu_eff are filled).
  const int u_lo = std::max(periodic_x ? 0 : 1, fb), u_hi = std::min(nx, fe);  // the solved x-faces (u_unknown) of the slab
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      if (three_d) u_diffusion_row<true>(*this, uu, du, j, k, u_lo, u_hi);
      else u_diffusion_row<false>(*this, uu, du, j, k, u_lo, u_hi);
    }
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j <= ny; ++j) {
      if (!v_unknown(j)) continue;
      if (three_d) v_diffusion_row<true>(*this, vv, dv, j, k, cb, ce);
      else v_diffusion_row<false>(*this, vv, dv, j, k, cb, ce);
    }
  if (!three_d) return;
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j < ny; ++j)
      if (w_unknown(k)) w_diffusion_row(*this, ww, dw, j, k, cb, ce);
}

namespace {

/// One tridiagonal line: the thread's scratch, split into the three diagonals, the right-hand
/// side and the cyclic solver's work space.
struct Line {
  double *a, *b, *c, *d, *w0, *w1, *w2;
  Line(std::vector<double>& scratch, int m) {
    double* s = scratch.data() + static_cast<std::size_t>(omp_get_thread_num()) * 7 * static_cast<std::size_t>(m);
    a = s;
    b = s + m;
    c = s + 2 * m;
    d = s + 3 * m;
    w0 = s + 4 * m;
    w1 = s + 5 * m;
    w2 = s + 6 * m;
  }
  /// Solves the n rows: cyclic when periodic, else with the end rows' ghosts either mirrored
  /// (Dirichlet tangential value: -coefficient) or copied (+coefficient), or left out (normal lines).
  void solve(int n, bool periodic, int lo_ghost, int hi_ghost) {
    if (periodic) {
      cyclic_thomas(n, a, b, c, d, w0, w1, w2);
      return;
    }
    b[0] += lo_ghost * a[0];
    b[n - 1] += hi_ghost * c[n - 1];
    thomas(n, a, b, c, d);
  }
};

}  // namespace

namespace {

// One ADI sweep of a lattice: in each of `planes` planes, `lines` lines of n rows from row
// `first`. row(plane, line, r, lower, diagonal, upper, right) gives the coefficients of row r,
// store(plane, line, r, x) takes its solution; wanted(plane, line) says which lines are unknowns.
// Periodic lines one at a time by the cyclic solver; the others kLineBatch neighbours at a time
// (line_solver.hpp), with the end rows' ghost rule lo, hi (-1 mirror, +1 copy, 0 none): the same
// operations per line either way.
template <class Wanted, class Row, class Store>
OVERTAKE_CFD_LINE_CLONES void sweep_lines(std::vector<double>& scratch, std::vector<double>& batch_scratch, int m, int planes, int lines, int n, int first, bool periodic,
                 double lo, double hi, Wanted wanted, Row row, Store store) {
  if (periodic) {
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k < planes; ++k)
      for (int p = 0; p < lines; ++p) {
        if (!wanted(k, p)) continue;
        Line L(scratch, m);
        for (int q = 0; q < n; ++q) row(k, p, first + q, L.a[q], L.b[q], L.c[q], L.d[q]);
        L.solve(n, true, 0, 0);
        for (int q = 0; q < n; ++q) store(k, p, first + q, L.d[q]);
      }
    return;
  }
  const int blocks = (lines + kLineBatch - 1) / kLineBatch;
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < planes; ++k)
    for (int blk = 0; blk < blocks; ++blk) {
      LineBatch L(batch_scratch, omp_get_thread_num(), m);
      const int p0 = blk * kLineBatch;
      bool lane[kLineBatch];
      for (int l = 0; l < kLineBatch; ++l) lane[l] = p0 + l < lines && wanted(k, p0 + l);
      solve_line_batch(
          L, n, lane,
          [&](int q, int l, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) { row(k, p0 + l, first + q, lower, diagonal, upper, right); },
          [&](LineBatch& batch) { line_batch_ghosts(batch, n, lane, lo, hi); },
          [&](int q, int l, double x) __attribute__((always_inline)) { store(k, p0 + l, first + q, x); });
    }
}

}  // namespace

void FlowSolver::State::implicit_diffusion(PaddedField& delta_u, PaddedField& delta_v, PaddedField& delta_w, double b) {
  const int m = line_length;
  const PaddedAxis& Z = az;
  // Ghost rule of a tangential line's ends: +1 copy (slip, outflow), -1 mirror (inflow, wall), 0 none.
  auto tangential = [](BoundaryKind kind) { return kind == BoundaryKind::inflow || kind == BoundaryKind::wall ? -1 : 1; };
  // Lines along x: on one process sweep_lines; across ranks, through the slabs in order.
  auto sweep_x = [&](int planes, int lines, int n, int first, bool periodic, double lo, double hi, auto wanted, auto row, auto store) {
    if (comm != nullptr) sweep_x_lines_across(*this, planes, lines, n, first, lo, hi, wanted, row, store);
    else sweep_lines(scratch, batch_scratch, m, planes, lines, n, first, periodic, lo, hi, wanted, row, store);
  };
  // The slab's solved x-faces (non-periodic ends: the boundary faces, whose delta is 0) and cells.
  const int u_first = periodic_x ? 0 : std::max(1, fb), u_rows = (periodic_x ? nx : std::min(nx, fe)) - u_first;
  const int faces = fe - fb;  // the u lines of the y and z sweeps: the slab's x-faces, from fb
  // ---- u lattice: x lines (faces i), then y lines (cells j), then z lines (cells k).
  sweep_x(
      nz, ny, u_rows, u_first, periodic_x, 0.0, 0.0, [](int, int) { return true; },
      [&](int k, int j, int i, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) {
        const double dxu = ax.centre(i) - ax.centre(i - 1);
        const double ae = b * nu_eff(i, j, k) / ((ax.face(i + 1) - ax.face(i)) * dxu);
        const double aw = b * nu_eff(i - 1, j, k) / ((ax.face(i) - ax.face(i - 1)) * dxu);
        lower = -aw;
        upper = -ae;
        diagonal = 1.0 + aw + ae;  // non-periodic ends: the boundary face's delta is 0
        right = delta_u(i, j, k);
      },
      [&](int k, int j, int i, double x) __attribute__((always_inline)) { delta_u(i, j, k) = x; });
  // y lines: ghost rows, inflow mirrors delta (Dirichlet tangential value), the others copy it.
  sweep_lines(
      scratch, batch_scratch, m, nz, faces, ny, 0, periodic_y, tangential(bc[y_min]), tangential(bc[y_max]), [&](int, int line) { return u_unknown(fb + line); },
      [&](int k, int line, int j, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) {
        const int i = fb + line;
        const double dy = ay.size(j);
        const double an = b * viscosity_xy(i, j + 1, k) / ((ay.centre(j + 1) - ay.centre(j)) * dy);
        const double as = b * viscosity_xy(i, j, k) / ((ay.centre(j) - ay.centre(j - 1)) * dy);
        lower = -as;
        upper = -an;
        diagonal = 1.0 + as + an;
        right = delta_u(i, j, k);
      },
      [&](int k, int line, int j, double x) __attribute__((always_inline)) { delta_u(fb + line, j, k) = x; });
  // z lines (3D): in each row j, the x-faces i side by side.
  if (three_d)
    sweep_lines(
        scratch, batch_scratch, m, ny, faces, nz, 0, periodic_z, tangential(bc_z[0]), tangential(bc_z[1]), [&](int, int line) { return u_unknown(fb + line); },
        [&](int j, int line, int k, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) {
          const int i = fb + line;
          const double dz = Z.size(k);
          const double at = b * viscosity_xz(i, j, k + 1) / ((Z.centre(k + 1) - Z.centre(k)) * dz);
          const double ab = b * viscosity_xz(i, j, k) / ((Z.centre(k) - Z.centre(k - 1)) * dz);
          lower = -ab;
          upper = -at;
          diagonal = 1.0 + ab + at;
          right = delta_u(i, j, k);
        },
        [&](int j, int line, int k, double x) __attribute__((always_inline)) { delta_u(fb + line, j, k) = x; });
  // ---- v lattice: x lines (cells i), then y lines (faces j), then z lines (cells k).
  sweep_x(
      nz, ny + 1, nxl, cb, periodic_x, tangential(bc[x_min]), tangential(bc[x_max]), [&](int, int j) { return v_unknown(j); },
      [&](int k, int j, int i, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) {
        const double dx = ax.size(i);
        const double ae = b * viscosity_xy(i + 1, j, k) / ((ax.centre(i + 1) - ax.centre(i)) * dx);
        const double aw = b * viscosity_xy(i, j, k) / ((ax.centre(i) - ax.centre(i - 1)) * dx);
        lower = -aw;
        upper = -ae;
        diagonal = 1.0 + aw + ae;
        right = delta_v(i, j, k);
      },
      [&](int k, int j, int i, double x) __attribute__((always_inline)) { delta_v(i, j, k) = x; });
  // y lines: non-periodic ends are the boundary faces, whose delta is 0 (rows 1 .. ny - 1).
  sweep_lines(
      scratch, batch_scratch, m, nz, nxl, periodic_y ? ny : ny - 1, periodic_y ? 0 : 1, periodic_y, 0.0, 0.0, [](int, int) { return true; },
      [&](int k, int line, int j, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) {
        const int i = cb + line;
        const double dyv = ay.centre(j) - ay.centre(j - 1);
        const double an = b * nu_eff(i, j, k) / ((ay.face(j + 1) - ay.face(j)) * dyv);
        const double as = b * nu_eff(i, j - 1, k) / ((ay.face(j) - ay.face(j - 1)) * dyv);
        lower = -as;
        upper = -an;
        diagonal = 1.0 + as + an;
        right = delta_v(i, j, k);
      },
      [&](int k, int line, int j, double x) __attribute__((always_inline)) { delta_v(cb + line, j, k) = x; });
  if (!three_d) return;
  // z lines: in each y-face row j, the cells i side by side.
  sweep_lines(
      scratch, batch_scratch, m, ny + 1, nxl, nz, 0, periodic_z, tangential(bc_z[0]), tangential(bc_z[1]), [&](int j, int) { return v_unknown(j); },
      [&](int j, int line, int k, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) {
        const int i = cb + line;
        const double dz = Z.size(k);
        const double at = b * viscosity_yz(i, j, k + 1) / ((Z.centre(k + 1) - Z.centre(k)) * dz);
        const double ab = b * viscosity_yz(i, j, k) / ((Z.centre(k) - Z.centre(k - 1)) * dz);
        lower = -ab;
        upper = -at;
        diagonal = 1.0 + ab + at;
        right = delta_v(i, j, k);
      },
      [&](int j, int line, int k, double x) __attribute__((always_inline)) { delta_v(cb + line, j, k) = x; });
  // ---- w lattice (3D): x lines (cells i), y lines (cells j), z lines (faces k).
  sweep_x(
      nz + 1, ny, nxl, cb, periodic_x, tangential(bc[x_min]), tangential(bc[x_max]), [&](int k, int) { return w_unknown(k); },
      [&](int k, int j, int i, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) {
        const double dx = ax.size(i);
        const double ae = b * viscosity_xz(i + 1, j, k) / ((ax.centre(i + 1) - ax.centre(i)) * dx);
        const double aw = b * viscosity_xz(i, j, k) / ((ax.centre(i) - ax.centre(i - 1)) * dx);
        lower = -aw;
        upper = -ae;
        diagonal = 1.0 + aw + ae;
        right = delta_w(i, j, k);
      },
      [&](int k, int j, int i, double x) __attribute__((always_inline)) { delta_w(i, j, k) = x; });
  sweep_lines(
      scratch, batch_scratch, m, nz + 1, nxl, ny, 0, periodic_y, tangential(bc[y_min]), tangential(bc[y_max]), [&](int k, int) { return w_unknown(k); },
      [&](int k, int line, int j, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) {
        const int i = cb + line;
        const double dy = ay.size(j);
        const double an = b * viscosity_yz(i, j + 1, k) / ((ay.centre(j + 1) - ay.centre(j)) * dy);
        const double as = b * viscosity_yz(i, j, k) / ((ay.centre(j) - ay.centre(j - 1)) * dy);
        lower = -as;
        upper = -an;
        diagonal = 1.0 + as + an;
        right = delta_w(i, j, k);
      },
      [&](int k, int line, int j, double x) __attribute__((always_inline)) { delta_w(cb + line, j, k) = x; });
  // z lines: non-periodic ends are the boundary faces, whose delta is 0 (rows 1 .. nz - 1).
  sweep_lines(
      scratch, batch_scratch, m, ny, nxl, periodic_z ? nz : nz - 1, periodic_z ? 0 : 1, periodic_z, 0.0, 0.0, [](int, int) { return true; },
      [&](int j, int line, int k, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) {
        const int i = cb + line;
        const double dzw = Z.centre(k) - Z.centre(k - 1);
        const double at = b * nu_eff(i, j, k) / ((Z.face(k + 1) - Z.face(k)) * dzw);
        const double ab = b * nu_eff(i, j, k - 1) / ((Z.face(k) - Z.face(k - 1)) * dzw);
        lower = -ab;
        upper = -at;
        diagonal = 1.0 + ab + at;
        right = delta_w(i, j, k);
      },
      [&](int j, int line, int k, double x) __attribute__((always_inline)) { delta_w(cb + line, j, k) = x; });
}

}  // namespace overtake::cfd
