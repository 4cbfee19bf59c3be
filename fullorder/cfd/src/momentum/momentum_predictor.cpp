// Phase 2: momentum predictor.
//
// Semi-discrete momentum equation on the MAC grid (kinematic pressure p/rho):
//   du/dt = C(u) + D(u) - grad p,   C(u) = -div(u u),   D(u) = div(nu_eff grad u)
// BDF2 in time, the pressure of the previous step (incremental pressure correction), diffusion
// implicit (implicit_diffusion.cpp), convection explicit with one outer corrector (PIMPLE-like,
// two outer iterations):
//   predictor  u(1) = (4 u^n - u^{n-1}) / 3 + (2 dt / 3) (2 C^n - C^{n-1} + D u(1) - grad p^n)
//   corrector  u*   = (4 u^n - u^{n-1}) / 3 + (2 dt / 3) (C(u(1)) + D u* - grad p^n)
// (first step: backward Euler in place of BDF2). The predicted u(1) is forced and projected
// before the corrector evaluates C on it.
// Extrapolation alone (SBDF2) is unstable for convection: its amplification on the imaginary axis
// is 1.0074 at |lambda dt| = 0.3 and 1.07 at 0.5. With the corrector it is 0.994 and 0.965, stable
// to |lambda dt| = 1.2 (and to -1.5 on the real axis), at the cost of a second evaluation of E.
// Convection in conservative form on each velocity control volume: the advecting velocity is
// linearly interpolated, the advected one by the chosen scheme (interpolate_face: central,
// limited-linear TVD, van Leer or upwind) from its upwind side. Diffusion: second-order central
// differences on the stretched grid. Boundary faces: inflow = freestream, slip = 0, outflow:
// convective condition du/dt + U_n du/dn = 0 (then corrected by the pressure step).
// 3D (nz > 1): the same with the z fluxes added to u and v, and w-momentum on the z-faces; in 2D
// the z terms are skipped, not added as zeros, so the plan-view results are those of a 2D code.
#include <cmath>

#include "flow_state.hpp"
#include "line_solver.hpp"

namespace overtake::cfd {


namespace {

// What the convection rows read: the axes and the advecting and advected velocities.
struct ConvectionRow {
  const PaddedAxis &X, &Y, &Z;
  const PaddedField &uu, &vv, &ww;
  bool three_d;
};

// u-momentum convection of row j in plane k, on the solved x-faces [lo, hi), into e_u: first the
// fluxes through the east faces of the row's u volumes (at the x centres c; the east face of face
// c - 1's volume is the west face of face c's), then each volume's sum, with no value carried from
// one face to the next, so both loops are vector operations. In 3D the z fluxes are added after,
// in the order a single pass would add them. `flux` holds hi - lo + 1 values.
template <ConvectionScheme S>
[[gnu::always_inline]] inline void u_row(const ConvectionRow& r, PaddedField& e_u, int j, int k, int lo, int hi, double* flux_row) {
  const PaddedAxis &X = r.X, &Y = r.Y, &Z = r.Z;
  const PaddedField &uu = r.uu, &vv = r.vv, &ww = r.ww;
  const bool three_d = r.three_d;
  const double sign = three_d ? 1.0 : -1.0;  // 3D: the sum is finished (and negated) with the z fluxes
  const double dy = Y.size(j);
  const double yn = Y.face(j + 1), ys = Y.face(j);
  // The row's y centres j - 2 .. j + 2 (and z below) in locals: loads the loops would repeat.
  const double y[5] = {Y.centre(j - 2), Y.centre(j - 1), Y.centre(j), Y.centre(j + 1), Y.centre(j + 2)};
  double* flux = flux_row - (lo - 1);  // flux[c], c in [lo - 1, hi)
#pragma omp simd
  for (int c = lo - 1; c < hi; ++c) {
    const double ua = 0.5 * (uu(c, j, k) + uu(c + 1, j, k));
    flux[c] = ua * upwind_face<S>(ua, uu(c - 1, j, k), uu(c, j, k), uu(c + 1, j, k), uu(c + 2, j, k), X.face(c - 1), X.face(c), X.face(c + 1),
                                  X.face(c + 2), X.centre(c));
  }
#pragma omp simd
  for (int i = lo; i < hi; ++i) {
    const double dxu = X.centre(i) - X.centre(i - 1);
    // North and south faces: v interpolated to (x_face(i), y_face).
    const double wx = (X.face(i) - X.centre(i - 1)) / (X.centre(i) - X.centre(i - 1));
    const double va_n = (1.0 - wx) * vv(i - 1, j + 1, k) + wx * vv(i, j + 1, k);
    const double va_s = (1.0 - wx) * vv(i - 1, j, k) + wx * vv(i, j, k);
    const double phi_n = upwind_face<S>(va_n, uu(i, j - 1, k), uu(i, j, k), uu(i, j + 1, k), uu(i, j + 2, k), y[1], y[2], y[3], y[4], yn);
    const double phi_s = upwind_face<S>(va_s, uu(i, j - 2, k), uu(i, j - 1, k), uu(i, j, k), uu(i, j + 1, k), y[0], y[1], y[2], y[3], ys);
    const double conv = (flux[i] - flux[i - 1]) / dxu + (va_n * phi_n - va_s * phi_s) / dy;
    e_u(i, j, k) = sign * conv;  // exact either way
  }
  if (!three_d) return;
  // Top and bottom faces: w interpolated to (x_face(i), z_face).
  const double zt = Z.face(k + 1), zb = Z.face(k), dz = Z.size(k);
  const double z[5] = {Z.centre(k - 2), Z.centre(k - 1), Z.centre(k), Z.centre(k + 1), Z.centre(k + 2)};
#pragma omp simd
  for (int i = lo; i < hi; ++i) {
    const double wx = (X.face(i) - X.centre(i - 1)) / (X.centre(i) - X.centre(i - 1));
    const double wa_t = (1.0 - wx) * ww(i - 1, j, k + 1) + wx * ww(i, j, k + 1);
    const double wa_b = (1.0 - wx) * ww(i - 1, j, k) + wx * ww(i, j, k);
    const double phi_t = upwind_face<S>(wa_t, uu(i, j, k - 1), uu(i, j, k), uu(i, j, k + 1), uu(i, j, k + 2), z[1], z[2], z[3], z[4], zt);
    const double phi_b = upwind_face<S>(wa_b, uu(i, j, k - 2), uu(i, j, k - 1), uu(i, j, k), uu(i, j, k + 1), z[0], z[1], z[2], z[3], zb);
    const double conv = e_u(i, j, k) + (wa_t * phi_t - wa_b * phi_b) / dz;
    e_u(i, j, k) = -conv;
  }
}

// v-momentum convection of the solved y-face row j in plane k, cells i in [lo, hi), into e_v: the
// fluxes through the x faces f of the row's v volumes first (the east face of cell i is the west
// face of cell i + 1), then the volumes. `flux_row` holds hi - lo + 1 values.
template <ConvectionScheme S>
[[gnu::always_inline]] inline void v_row(const ConvectionRow& r, PaddedField& e_v, int j, int k, int lo, int hi, double* flux_row) {
  const PaddedAxis &X = r.X, &Y = r.Y, &Z = r.Z;
  const PaddedField &uu = r.uu, &vv = r.vv, &ww = r.ww;
  const bool three_d = r.three_d;
  const double sign = three_d ? 1.0 : -1.0;  // 3D: the sum is finished (and negated) with the z fluxes
  const double ys = Y.centre(j - 1), yn = Y.centre(j);
  const double dyv = yn - ys;
  const double wy = (Y.face(j) - Y.centre(j - 1)) / (Y.centre(j) - Y.centre(j - 1));
  // The row's y faces j - 2 .. j + 2 (and z centres below) in locals: loads the loops would repeat.
  const double y[5] = {Y.face(j - 2), Y.face(j - 1), Y.face(j), Y.face(j + 1), Y.face(j + 2)};
  double* flux = flux_row - lo;  // flux[f], f in [lo, hi]
#pragma omp simd
  for (int f = lo; f <= hi; ++f) {
    const double ua = (1.0 - wy) * uu(f, j - 1, k) + wy * uu(f, j, k);
    flux[f] = ua * upwind_face<S>(ua, vv(f - 2, j, k), vv(f - 1, j, k), vv(f, j, k), vv(f + 1, j, k), X.centre(f - 2), X.centre(f - 1),
                                  X.centre(f), X.centre(f + 1), X.face(f));
  }
#pragma omp simd
  for (int i = lo; i < hi; ++i) {
    const double dx = X.size(i);
    const double va_n = 0.5 * (vv(i, j, k) + vv(i, j + 1, k));
    const double va_s = 0.5 * (vv(i, j - 1, k) + vv(i, j, k));
    const double phi_n = upwind_face<S>(va_n, vv(i, j - 1, k), vv(i, j, k), vv(i, j + 1, k), vv(i, j + 2, k), y[1], y[2], y[3], y[4], yn);
    const double phi_s = upwind_face<S>(va_s, vv(i, j - 2, k), vv(i, j - 1, k), vv(i, j, k), vv(i, j + 1, k), y[0], y[1], y[2], y[3], ys);
    const double conv = (va_n * phi_n - va_s * phi_s) / dyv + (flux[i + 1] - flux[i]) / dx;
    e_v(i, j, k) = sign * conv;  // exact either way
  }
  if (!three_d) return;
  const double zt = Z.face(k + 1), zb = Z.face(k), dz = Z.size(k);
  const double z[5] = {Z.centre(k - 2), Z.centre(k - 1), Z.centre(k), Z.centre(k + 1), Z.centre(k + 2)};
#pragma omp simd
  for (int i = lo; i < hi; ++i) {
    const double wa_t = (1.0 - wy) * ww(i, j - 1, k + 1) + wy * ww(i, j, k + 1);
    const double wa_b = (1.0 - wy) * ww(i, j - 1, k) + wy * ww(i, j, k);
    const double phi_t = upwind_face<S>(wa_t, vv(i, j, k - 1), vv(i, j, k), vv(i, j, k + 1), vv(i, j, k + 2), z[1], z[2], z[3], z[4], zt);
    const double phi_b = upwind_face<S>(wa_b, vv(i, j, k - 2), vv(i, j, k - 1), vv(i, j, k), vv(i, j, k + 1), z[0], z[1], z[2], z[3], zb);
    const double conv = e_v(i, j, k) + (wa_t * phi_t - wa_b * phi_b) / dz;
    e_v(i, j, k) = -conv;
  }
}

// w-momentum convection (3D) of the solved z-face row j in plane k, cells i in [lo, hi), into e_w;
// each volume's x fluxes computed on both of its faces, as before, in one vector pass.
template <ConvectionScheme S>
[[gnu::always_inline]] inline void w_row(const ConvectionRow& r, PaddedField& e_w, int j, int k, int lo, int hi) {
  const PaddedAxis &X = r.X, &Y = r.Y, &Z = r.Z;
  const PaddedField &uu = r.uu, &vv = r.vv, &ww = r.ww;
  const double zb = Z.centre(k - 1), zt = Z.centre(k);
  const double dzw = zt - zb;
  const double wz = (Z.face(k) - Z.centre(k - 1)) / (Z.centre(k) - Z.centre(k - 1));
  const double dy = Y.size(j);
  const double yn = Y.face(j + 1), ys = Y.face(j);
  // The row's z faces k - 2 .. k + 2 and y centres j - 2 .. j + 2 in locals: loads the loop would repeat.
  const double z[5] = {Z.face(k - 2), Z.face(k - 1), Z.face(k), Z.face(k + 1), Z.face(k + 2)};
  const double y[5] = {Y.centre(j - 2), Y.centre(j - 1), Y.centre(j), Y.centre(j + 1), Y.centre(j + 2)};
#pragma omp simd
  for (int i = lo; i < hi; ++i) {
    const double dx = X.size(i);
    const double xe = X.face(i + 1), xw = X.face(i);
    const double wa_t = 0.5 * (ww(i, j, k) + ww(i, j, k + 1));
    const double wa_b = 0.5 * (ww(i, j, k - 1) + ww(i, j, k));
    const double phi_t = upwind_face<S>(wa_t, ww(i, j, k - 1), ww(i, j, k), ww(i, j, k + 1), ww(i, j, k + 2), z[1], z[2], z[3], z[4], zt);
    const double phi_b = upwind_face<S>(wa_b, ww(i, j, k - 2), ww(i, j, k - 1), ww(i, j, k), ww(i, j, k + 1), z[0], z[1], z[2], z[3], zb);
    const double ua_e = (1.0 - wz) * uu(i + 1, j, k - 1) + wz * uu(i + 1, j, k);
    const double ua_w = (1.0 - wz) * uu(i, j, k - 1) + wz * uu(i, j, k);
    const double phi_e = upwind_face<S>(ua_e, ww(i - 1, j, k), ww(i, j, k), ww(i + 1, j, k), ww(i + 2, j, k), X.centre(i - 1), X.centre(i),
                                        X.centre(i + 1), X.centre(i + 2), xe);
    const double phi_w = upwind_face<S>(ua_w, ww(i - 2, j, k), ww(i - 1, j, k), ww(i, j, k), ww(i + 1, j, k), X.centre(i - 2), X.centre(i - 1),
                                        X.centre(i), X.centre(i + 1), xw);
    const double va_n = (1.0 - wz) * vv(i, j + 1, k - 1) + wz * vv(i, j + 1, k);
    const double va_s = (1.0 - wz) * vv(i, j, k - 1) + wz * vv(i, j, k);
    const double phi_n = upwind_face<S>(va_n, ww(i, j - 1, k), ww(i, j, k), ww(i, j + 1, k), ww(i, j + 2, k), y[1], y[2], y[3], y[4], yn);
    const double phi_s = upwind_face<S>(va_s, ww(i, j - 2, k), ww(i, j - 1, k), ww(i, j, k), ww(i, j + 1, k), y[0], y[1], y[2], y[3], ys);
    const double conv = (wa_t * phi_t - wa_b * phi_b) / dzw + (ua_e * phi_e - ua_w * phi_w) / dx + (va_n * phi_n - va_s * phi_s) / dy;
    e_w(i, j, k) = -conv;
  }
}

}  // namespace

OVERTAKE_CFD_LINE_CLONES void FlowSolver::State::explicit_terms(PaddedField& uu, PaddedField& vv, PaddedField& ww, PaddedField& e_u, PaddedField& e_v,
                                       PaddedField& e_w) {
  // u^n's ghosts and relaxation target are the ambient flow at the old level.
  struct Level {
    bool& flag;
    ~Level() { flag = false; }
  } level{at_old_level};
  at_old_level = &uu == &u;
  fill_ghosts(uu, vv);
  if (three_d) fill_ghosts_z(uu, vv, ww);
  const ConvectionScheme scheme = options.convection;
  const PaddedAxis& X = ax;
  const PaddedAxis& Y = ay;
  const PaddedAxis& Z = az;
  // u-momentum on x-faces and v-momentum on y-faces, a row at a time (u_row, v_row above).
  const ConvectionRow row{X, Y, Z, uu, vv, ww, three_d};
  const int u_lo = std::max(periodic_x ? 0 : 1, fb), u_hi = std::min(nx, fe);  // the solved x-faces (u_unknown) of the slab
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      double* flux = row_buffer(0);
      switch (scheme) {
        case ConvectionScheme::central: u_row<ConvectionScheme::central>(row, e_u, j, k, u_lo, u_hi, flux); break;
        case ConvectionScheme::upwind: u_row<ConvectionScheme::upwind>(row, e_u, j, k, u_lo, u_hi, flux); break;
        case ConvectionScheme::limited_linear: u_row<ConvectionScheme::limited_linear>(row, e_u, j, k, u_lo, u_hi, flux); break;
        case ConvectionScheme::van_leer: u_row<ConvectionScheme::van_leer>(row, e_u, j, k, u_lo, u_hi, flux); break;
      }
    }
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j <= ny; ++j) {
      if (!v_unknown(j)) continue;
      double* flux = row_buffer(0);
      switch (scheme) {
        case ConvectionScheme::central: v_row<ConvectionScheme::central>(row, e_v, j, k, cb, ce, flux); break;
        case ConvectionScheme::upwind: v_row<ConvectionScheme::upwind>(row, e_v, j, k, cb, ce, flux); break;
        case ConvectionScheme::limited_linear: v_row<ConvectionScheme::limited_linear>(row, e_v, j, k, cb, ce, flux); break;
        case ConvectionScheme::van_leer: v_row<ConvectionScheme::van_leer>(row, e_v, j, k, cb, ce, flux); break;
      }
    }
  if (options.plan_view_relaxation > 0.0) plan_view_relaxation(uu, vv, e_u, e_v);
  if (!three_d) return;

  // w-momentum on z-faces (3D), a row at a time (w_row above).
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j < ny; ++j) {
      if (!w_unknown(k)) continue;
      switch (scheme) {
        case ConvectionScheme::central: w_row<ConvectionScheme::central>(row, e_w, j, k, cb, ce); break;
        case ConvectionScheme::upwind: w_row<ConvectionScheme::upwind>(row, e_w, j, k, cb, ce); break;
        case ConvectionScheme::limited_linear: w_row<ConvectionScheme::limited_linear>(row, e_w, j, k, cb, ce); break;
        case ConvectionScheme::van_leer: w_row<ConvectionScheme::van_leer>(row, e_w, j, k, cb, ce); break;
      }
    }
}

// The plan view's relaxation toward the freestream (FlowOptions::plan_view_relaxation),
//   E += -lambda (1 - alpha) (u - U_inf),
// added to the explicit terms, so extrapolated and corrected like convection (explicit: stable
// for lambda dt well below 1; lambda = 10 /s at dt = 1 ms is 0.01). Weighted by the fluid
// fraction 1 - alpha of the forced faces: inside a body the direct forcing sets the velocity, and
// a relaxation there would enter the body's load through the forcing.
void FlowSolver::State::plan_view_relaxation(const PaddedField& uu, const PaddedField& vv, PaddedField& e_u, PaddedField& e_v) {
  // Toward the ambient flow (the freestream, or FlowOptions::ambient at the step's new level).
  const double lambda = options.plan_view_relaxation;
#pragma omp parallel for schedule(static)
  for (int j = 0; j < ny; ++j)
    for (int i = fb; i < fe; ++i)
      if (u_unknown(i)) e_u(i, j, 0) -= lambda * (uu(i, j, 0) - inflow_u(i));
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= ny; ++j) {
    if (!v_unknown(j)) continue;
    for (int i = cb; i < ce; ++i) e_v(i, j, 0) -= lambda * (vv(i, j, 0) - inflow_v(i));
  }
  for (const Body& b : bodies) {
    for (const ForcedFace& f : b.u_faces) e_u.a[f.index] += f.alpha * lambda * (uu.a[f.index] - inflow_u(uu.column(f.index)));
    for (const ForcedFace& f : b.v_faces) e_v.a[f.index] += f.alpha * lambda * (vv.a[f.index] - inflow_v(vv.column(f.index)));
  }
}

void FlowSolver::State::momentum_predictor(double beta, bool bdf2, bool corrector) {
  const double dt = options.dt;
  if (corrector) {
    explicit_terms(us, vs, ws, eu_pass, ev_pass, ew_pass);
  } else {
    explicit_terms(u, v, w, eu, ev, ew);  // also fills the ghosts of u^n
    fill_viscosity_ghosts();
    diffusion_terms(u, v, w);
  }
  exchange_x(p, false);  // across ranks: the pressure west of the slab, for its first faces' gradient
  if (periodic_x || periodic_y || periodic_z) {
    // Pressure ghosts are needed only where a u/v/w face straddles a periodic boundary.
    for (int k = 0; k < nz; ++k) {
      for (int j = 0; j < ny; ++j) {
        p(-1, j, k) = periodic_x ? p(nx - 1, j, k) : p(0, j, k);
        p(nx, j, k) = periodic_x ? p(0, j, k) : p(nx - 1, j, k);
      }
      for (int i = -1; i <= nx; ++i) {
        p(i, -1, k) = periodic_y ? p(i, ny - 1, k) : p(i, 0, k);
        p(i, ny, k) = periodic_y ? p(i, 0, k) : p(i, ny - 1, k);
      }
    }
    if (three_d)
      for (int j = -1; j <= ny; ++j)
        for (int i = -1; i <= nx; ++i) {
          p(i, j, -1) = periodic_z ? p(i, j, nz - 1) : p(i, j, 0);
          p(i, j, nz) = periodic_z ? p(i, j, 0) : p(i, j, nz - 1);
        }
  }
  // E used: extrapolated 2 E^n - E^{n-1} (BDF2 predictor), E^n (Euler predictor), E(u(1)) (corrector).
  auto explicit_term = [&](const PaddedField& e_pass, const PaddedField& e, const PaddedField& e_old, std::size_t at) {
    if (corrector) return e_pass.a[at];
    return bdf2 ? 2.0 * e.a[at] - e_old.a[at] : e.a[at];
  };
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = fb; i < fe; ++i) {
        if (!u_unknown(i)) continue;
        const std::size_t at = u.index(i, j, k);
        const double gradp = (p(i, j, k) - p(i - 1, j, k)) / (ax.centre(i) - ax.centre(i - 1));
        const double base = bdf2 ? (4.0 * u.a[at] - u_old.a[at]) / 3.0 : u.a[at];
        us.a[at] = base - u.a[at] + beta * dt * (explicit_term(eu_pass, eu, eu_old, at) + du.a[at] - gradp);  // delta right-hand side
        // The ambient wind's source acts on every solved face, a body's too: a uniform
        // acceleration of the air is a pressure gradient, which acts on the body's volume.
        if (ambient_source) us.a[at] += source_u_face[static_cast<std::size_t>(i + PaddedField::kGhost)];
      }
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j <= ny; ++j) {
      if (!v_unknown(j)) continue;
      for (int i = cb; i < ce; ++i) {
        const std::size_t at = v.index(i, j, k);
        const double gradp = (p(i, j, k) - p(i, j - 1, k)) / (ay.centre(j) - ay.centre(j - 1));
        const double base = bdf2 ? (4.0 * v.a[at] - v_old.a[at]) / 3.0 : v.a[at];
        vs.a[at] = base - v.a[at] + beta * dt * (explicit_term(ev_pass, ev, ev_old, at) + dv.a[at] - gradp);
        if (ambient_source)
          vs.a[at] += (corrector ? source_v_centre_corrector : source_v_centre)[static_cast<std::size_t>(i + PaddedField::kGhost)];
      }
    }
  if (three_d) {
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j < ny; ++j) {
        if (!w_unknown(k)) continue;
        for (int i = cb; i < ce; ++i) {
          const std::size_t at = w.index(i, j, k);
          const double gradp = (p(i, j, k) - p(i, j, k - 1)) / (az.centre(k) - az.centre(k - 1));
          const double base = bdf2 ? (4.0 * w.a[at] - w_old.a[at]) / 3.0 : w.a[at];
          ws.a[at] = base - w.a[at] + beta * dt * (explicit_term(ew_pass, ew, ew_old, at) + dw.a[at] - gradp);
        }
      }
  }
  // Implicit diffusion (implicit_diffusion.cpp), then back from the increment to the velocity.
  implicit_diffusion(us, vs, ws, beta * dt);
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = fb; i < fe; ++i)
        if (u_unknown(i)) us(i, j, k) += u(i, j, k);
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j <= ny; ++j)
      if (v_unknown(j))
        for (int i = cb; i < ce; ++i) vs(i, j, k) += v(i, j, k);
  if (three_d) {
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j < ny; ++j)
        if (w_unknown(k))
          for (int i = cb; i < ce; ++i) ws(i, j, k) += w(i, j, k);
  }
  const PaddedAxis& X = ax;
  const PaddedAxis& Y = ay;

  // Boundary faces.
  if (!periodic_x) {
    const double un = std::max(std::fabs(options.freestream.x()), 1e-6);
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j) {
        for (int side = 0; side < 2; ++side) {
          if (!(side == 0 ? x_min_here : x_max_here)) continue;  // a cut side of the slab
          const int i = side == 0 ? 0 : nx;
          const int inner = side == 0 ? 1 : nx - 1;
          switch (bc[side == 0 ? x_min : x_max]) {
            case BoundaryKind::inflow: us(i, j, k) = inflow_u(i); break;
            case BoundaryKind::slip: us(i, j, k) = 0.0; break;
            case BoundaryKind::outflow:
              us(i, j, k) = u(i, j, k) - dt * un * (u(i, j, k) - u(inner, j, k)) / std::fabs(X.face(i) - X.face(inner));
              // The ambient wind's change over the step at this face (the convective update above
              // is a backward-Euler one from u^n, and carries nothing along the side).
              if (options.ambient_wind) us(i, j, k) += inflow_u(i) - ambient_u_face_old[static_cast<std::size_t>(i + PaddedField::kGhost)];
              break;
            case BoundaryKind::periodic:
            case BoundaryKind::wall: break;  // build_boundaries allows walls on the z sides only
          }
        }
      }
  }
  if (!periodic_y) {
    const double vn = std::max(std::fabs(options.freestream.y()), 1e-6);
    for (int k = 0; k < nz; ++k)
      for (int i = cb; i < ce; ++i) {
        for (int side = 0; side < 2; ++side) {
          const int j = side == 0 ? 0 : ny;
          const int inner = side == 0 ? 1 : ny - 1;
          switch (bc[side == 0 ? y_min : y_max]) {
            case BoundaryKind::inflow: vs(i, j, k) = inflow_v(i); break;
            case BoundaryKind::slip: vs(i, j, k) = 0.0; break;
            case BoundaryKind::outflow:
              vs(i, j, k) = v(i, j, k) - dt * vn * (v(i, j, k) - v(i, inner, k)) / std::fabs(Y.face(j) - Y.face(inner));
              if (options.ambient_wind) vs(i, j, k) += inflow_v(i) - ambient_v_centre_old[static_cast<std::size_t>(i + PaddedField::kGhost)];
              break;
            case BoundaryKind::periodic:
            case BoundaryKind::wall: break;
          }
        }
      }
  }
  if (three_d && !periodic_z)  // slip or wall top and bottom: no flow through them
    for (int j = 0; j < ny; ++j)
      for (int i = cb; i < ce; ++i) {
        ws(i, j, 0) = 0.0;
        ws(i, j, nz) = 0.0;
      }
}

}  // namespace overtake::cfd
