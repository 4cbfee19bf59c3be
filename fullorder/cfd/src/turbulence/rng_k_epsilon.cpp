// Phase 6: RNG k-epsilon turbulence, its closure in overtake/cfd/rng_k_epsilon.hpp (the
// equations, the wall function and their references are there).
//
// Discretization: cell centres; convection by the TVD scheme of the momentum equations with the
// new face velocities; diffusion implicit by ADI; the sinks eps/k and C2* eps/k point-implicit;
// backward Euler in time (first order: turbulence is the slow, dissipative part; the momentum
// equations keep BDF2). Steps of RngKEpsilon::correct:
//   1. the wall cells (a surface within one cell) where bodies moved;
//   2. the diffusivities nu + nu_t/sigma from the previous step's nu_t;
//   3. per cell: S^2 from the velocity gradients, the closure's sources (rng_cell_sources), the
//      wall function in wall cells (scalable_wall_function), convection and explicit diffusion:
//      the delta-form right-hand sides with their implicit sink scalings;
//   4. ADI sweeps for delta k and delta eps;
//   5. k and eps updated and floored, held at the inflow values inside bodies, eps of the wall
//      cells from the wall function (wall_epsilon); nu_t with the realizability bound
//      (realizable_nu_t), and nu_eff = nu + nu_t (the wall-function viscosity in wall cells).
// The wall distance is the outline's signed distance (0 < d < one cell). Inside bodies k and
// eps are held at the inflow values and nu_t = 0. 3D: the same with the z fluxes, S^2 with all
// nine gradients, a third ADI sweep, the wall layer one cell of size (dx dy dz)^(1/3) from a
// surface body or from the ground (a z-min wall, normal +z, moving at FlowOptions::wall_velocity).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "flow_state.hpp"
#include "line_solver.hpp"
#include "lines_across.hpp"

namespace overtake::cfd {

namespace {

}  // namespace

void FlowSolver::State::update_wall_cells() {
  const auto n = static_cast<std::size_t>(nxl * ny * nz);  // the slab's cells
  wall_distance.assign(n, std::numeric_limits<double>::infinity());
  wall_velocity.assign(n, Eigen::Vector2d::Zero());
  wall_normal.assign(n, Eigen::Vector2d::Zero());
  if (three_d) {
    wall_normal_z.assign(n, 0.0);
    wall_velocity_z.assign(n, 0.0);
  }
  for (const Body& b : bodies) {
    const BodyState& s = b.state;
    const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
    if (b.surface_body) {
      // 3D: the cells around the surface's reach; normal from the raster's central differences.
      const RigidMotion m(s);
      const BodyReach reach = b.reach(m);
      const double reach3 = reach.horizontal + 3.0 * std::max({grid.x.min_size(), grid.y.min_size(), grid.z.min_size()});
      const auto i_lo = static_cast<int>(grid.x.locate(m.origin.x() - reach3)), i_hi = static_cast<int>(grid.x.locate(m.origin.x() + reach3));
      const auto j_lo = static_cast<int>(grid.y.locate(m.origin.y() - reach3)), j_hi = static_cast<int>(grid.y.locate(m.origin.y() + reach3));
      const double margin = 3.0 * grid.z.min_size();
      const auto k_lo = static_cast<int>(grid.z.locate(reach.z_low - margin)), k_hi = static_cast<int>(grid.z.locate(reach.z_high + margin));
      for (int k = k_lo; k <= k_hi; ++k)
        for (int j = j_lo; j <= j_hi; ++j)
          for (int i = std::max(i_lo, cb); i <= std::min(i_hi, ce - 1); ++i) {
            const Eigen::Vector3d r = Eigen::Vector3d(ax.centre(i), ay.centre(j), az.centre(k)) - m.origin;
            const Eigen::Vector3d local = m.to_body(r);
            const double layer = std::cbrt(ax.size(i) * ay.size(j) * az.size(k));
            const double d = b.signed_distance_3d(local, layer);
            const auto idx = static_cast<std::size_t>(cell(i, j, k));
            if (d >= wall_distance[idx]) continue;
            wall_distance[idx] = d;
            const Eigen::Vector3d wall = m.velocity_at(r);
            wall_velocity[idx] = wall.head<2>();
            wall_velocity_z[idx] = wall.z();
            wall_normal[idx] = Eigen::Vector2d::Zero();
            wall_normal_z[idx] = 0.0;
            if (d >= layer) continue;
            const Eigen::Vector3d gg = m.to_grid(b.distance_gradient_3d(local));
            const double gn = gg.norm();
            if (gn <= 0.0) continue;
            wall_normal[idx] = Eigen::Vector2d(gg.x() / gn, gg.y() / gn);
            wall_normal_z[idx] = gg.z() / gn;
          }
      continue;
    }
    const double reach = b.outline.radius() + 3.0 * std::max(grid.x.min_size(), grid.y.min_size());
    const auto i_lo = static_cast<int>(grid.x.locate(s.position.x() - reach)), i_hi = static_cast<int>(grid.x.locate(s.position.x() + reach));
    const auto j_lo = static_cast<int>(grid.y.locate(s.position.y() - reach)), j_hi = static_cast<int>(grid.y.locate(s.position.y() + reach));
    for (int j = j_lo; j <= j_hi; ++j)
      for (int i = std::max(i_lo, cb); i <= std::min(i_hi, ce - 1); ++i) {
        const Eigen::Vector2d r = Eigen::Vector2d(ax.centre(i), ay.centre(j)) - s.position;
        const Eigen::Vector2d local(c * r.x() + sn * r.y(), -sn * r.x() + c * r.y());
        // The distance is used only below the cell size (the wall-function layer, and d <= 0 inside):
        // farther away any value beyond it will do, and the normal is not needed (left zero).
        const double layer = std::sqrt(ax.size(i) * ay.size(j));
        const double d = b.signed_distance(local, layer);
        const auto idx = static_cast<std::size_t>(cell(i, j, 0));
        if (d >= wall_distance[idx]) continue;
        wall_distance[idx] = d;
        wall_velocity[idx] = s.velocity + s.yaw_rate * Eigen::Vector2d(-r.y(), r.x());
        if (d >= layer) {
          wall_normal[idx] = Eigen::Vector2d::Zero();
          continue;
        }
        const Eigen::Vector2d g_local = b.distance_gradient(local);
        Eigen::Vector2d g(c * g_local.x() - sn * g_local.y(), sn * g_local.x() + c * g_local.y());
        const double gn = g.norm();
        wall_normal[idx] = gn > 0 ? Eigen::Vector2d(g / gn) : Eigen::Vector2d::Zero();
      }
  }
  // 3D: the ground, in the cells nearer to it than to a body and within one cell of it.
  if (three_d && bc_z[0] == BoundaryKind::wall) {
    // Planes farther from the ground than the largest cell of the plane are skipped whole: this
    // runs every step while a body moves.
    double widest = 0.0;
    for (int i = 0; i < nx; ++i) widest = std::max(widest, ax.size(i));
    double deepest = 0.0;
    for (int j = 0; j < ny; ++j) deepest = std::max(deepest, ay.size(j));
    for (int k = 0; k < nz; ++k) {
      if (az.centre(k) - az.face(0) >= std::cbrt(widest * deepest * az.size(k))) continue;
      for (int j = 0; j < ny; ++j)
        for (int i = cb; i < ce; ++i) {
          const double d = az.centre(k) - az.face(0);
          const auto idx = static_cast<std::size_t>(cell(i, j, k));
          if (d >= std::cbrt(ax.size(i) * ay.size(j) * az.size(k)) || d >= wall_distance[idx]) continue;
          wall_distance[idx] = d;
          wall_velocity[idx] = options.wall_velocity;
          wall_velocity_z[idx] = 0.0;
          wall_normal[idx] = Eigen::Vector2d::Zero();
          wall_normal_z[idx] = 1.0;
        }
    }
  }
}

namespace {

// One sweep of scalar_adi: in each of `planes` planes, `lines` lines of n rows, kLineBatch
// neighbouring lines at a time (line_solver.hpp); lanes beyond the plane are identity rows.
// row(plane, line, q, lower, diagonal, upper, right) sets row q, store(plane, line, q, x) takes
// the solution. The end rows: the ghost rule lo, hi (-1 mirror, +1 copy) or, periodic,
// wrap(plane, line, d_0, a_0, d_last, c_last), which moves the wrap coupling to the right-hand side.
template <class Row, class Wrap, class Store>
OVERTAKE_CFD_LINE_CLONES void sweep_scalar_lines(std::vector<double>& batch_scratch, int m, int planes, int lines, int n, bool periodic, double lo,
                                                 double hi, Row row, Wrap wrap, Store store) {
  constexpr int W = kLineBatch;
  const int blocks = (lines + W - 1) / W;
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < planes; ++k)
    for (int blk = 0; blk < blocks; ++blk) {
      LineBatch L(batch_scratch, omp_get_thread_num(), m);
      const int p0 = blk * W;
      bool lane[W];
      for (int l = 0; l < W; ++l) lane[l] = p0 + l < lines;
      solve_line_batch(
          L, n, lane,
          [&](int q, int l, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) {
            row(k, p0 + l, q, lower, diagonal, upper, right);
          },
          [&](LineBatch& batch) {
            if (!periodic) {
              line_batch_ghosts(batch, n, lane, lo, hi);
              return;
            }
            for (int l = 0; l < W; ++l)
              if (lane[l]) wrap(k, p0 + l, batch.d[l], batch.a[l], batch.d[(n - 1) * W + l], batch.c[(n - 1) * W + l]);
          },
          [&](int q, int l, double x) __attribute__((always_inline)) { store(k, p0 + l, q, x); });
    }
}

}  // namespace

void FlowSolver::State::scalar_adi(PaddedField& delta, const PaddedField& gamma, const PaddedField& scale, double dt_, bool dirichlet_inflow) {
  const int m = line_length;
  // [I - dt Dx / scale] w = rhs / scale, then [I - dt Dy / scale] delta = w (3D: and a z sweep).
  // Periodic scalar lines (tests of homogeneous turbulence only) are approximate: the wrap
  // coupling is taken from the right-hand side, which is exact for homogeneous fields. Ghosts: a
  // Dirichlet inflow mirrors, the other sides copy; z: zero-gradient ghosts on slip and wall sides
  // (the wall cells' values are set by the wall function).
  const auto ghost = [&](Side side) { return dirichlet_inflow && bc[side] == BoundaryKind::inflow ? -1.0 : 1.0; };
  // x lines: in each plane, the rows j side by side (across ranks through the slabs in order).
  const auto x_row = [&](int kz, int j, int i, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) {
    const double dx = ax.size(i);
    const double ge = 0.5 * (gamma(i, j, kz) + gamma(i + 1, j, kz)), gw = 0.5 * (gamma(i - 1, j, kz) + gamma(i, j, kz));
    const double ae = dt_ * ge / ((ax.centre(i + 1) - ax.centre(i)) * dx) / scale(i, j, kz);
    const double aw = dt_ * gw / ((ax.centre(i) - ax.centre(i - 1)) * dx) / scale(i, j, kz);
    lower = -aw;
    upper = -ae;
    diagonal = 1.0 + aw + ae;
    right = delta(i, j, kz) / scale(i, j, kz);
  };
  const auto x_store = [&](int kz, int j, int i, double x) __attribute__((always_inline)) { delta(i, j, kz) = x; };
  if (comm != nullptr) {
    sweep_x_lines_across(*this, nz, ny, nxl, cb, ghost(x_min), ghost(x_max), [](int, int) { return true; }, x_row, x_store);
  } else {
    sweep_scalar_lines(
        batch_scratch, m, nz, ny, nx, periodic_x, ghost(x_min), ghost(x_max), x_row,
        [&](int kz, int j, double& d0, double a0, double& d_last, double c_last) {
          d0 -= a0 * delta(nx - 1, j, kz) / scale(nx - 1, j, kz);
          d_last -= c_last * delta(0, j, kz) / scale(0, j, kz);
        },
        x_store);
  }
  // y lines: in each plane, the columns i of the slab side by side.
  sweep_scalar_lines(
      batch_scratch, m, nz, nxl, ny, periodic_y, ghost(y_min), ghost(y_max),
      [&](int kz, int line, int j, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) {
        const int i = cb + line;
        const double dy = ay.size(j);
        const double gn = 0.5 * (gamma(i, j, kz) + gamma(i, j + 1, kz)), gs = 0.5 * (gamma(i, j - 1, kz) + gamma(i, j, kz));
        const double an = dt_ * gn / ((ay.centre(j + 1) - ay.centre(j)) * dy) / scale(i, j, kz);
        const double as = dt_ * gs / ((ay.centre(j) - ay.centre(j - 1)) * dy) / scale(i, j, kz);
        lower = -as;
        upper = -an;
        diagonal = 1.0 + as + an;
        right = delta(i, j, kz);
      },
      [&](int kz, int line, double& d0, double a0, double& d_last, double c_last) {
        d0 -= a0 * delta(cb + line, ny - 1, kz);
        d_last -= c_last * delta(cb + line, 0, kz);
      },
      [&](int kz, int line, int j, double x) __attribute__((always_inline)) { delta(cb + line, j, kz) = x; });
  if (!three_d) return;
  // z lines: in each row j, the cells i of the slab side by side.
  sweep_scalar_lines(
      batch_scratch, m, ny, nxl, nz, periodic_z, 1.0, 1.0,
      [&](int j, int line, int kz, double& lower, double& diagonal, double& upper, double& right) __attribute__((always_inline)) {
        const int i = cb + line;
        const double dz = az.size(kz);
        const double gt = 0.5 * (gamma(i, j, kz) + gamma(i, j, kz + 1)), gb = 0.5 * (gamma(i, j, kz - 1) + gamma(i, j, kz));
        const double at = dt_ * gt / ((az.centre(kz + 1) - az.centre(kz)) * dz) / scale(i, j, kz);
        const double ab = dt_ * gb / ((az.centre(kz) - az.centre(kz - 1)) * dz) / scale(i, j, kz);
        lower = -ab;
        upper = -at;
        diagonal = 1.0 + ab + at;
        right = delta(i, j, kz);
      },
      [&](int j, int line, double& d0, double a0, double& d_last, double c_last) {
        d0 -= a0 * delta(cb + line, j, nz - 1);
        d_last -= c_last * delta(cb + line, j, 0);
      },
      [&](int j, int line, int kz, double x) __attribute__((always_inline)) { delta(cb + line, j, kz) = x; });
}

void FlowSolver::State::fill_scalar_ghosts(PaddedField& f, double inflow_value) const {
  constexpr int G = PaddedField::kGhost;
  for (int kz = 0; kz < nz; ++kz)
    for (int j = 0; j < ny; ++j)
      for (int k = 1; k <= G; ++k) {
        if (periodic_x) {
          f(-k, j, kz) = f(nx - k, j, kz);
          f(nx - 1 + k, j, kz) = f(k - 1, j, kz);
        } else {
          if (x_min_here) f(-k, j, kz) = bc[x_min] == BoundaryKind::inflow ? 2.0 * inflow_value - f(k - 1, j, kz) : f(k - 1, j, kz);
          if (x_max_here) f(nx - 1 + k, j, kz) = bc[x_max] == BoundaryKind::inflow ? 2.0 * inflow_value - f(nx - k, j, kz) : f(nx - k, j, kz);
        }
      }
  exchange_x(f, false);
  for (int kz = 0; kz < nz; ++kz) {
    for (int i = cb - G; i < ce + G; ++i)
      for (int k = 1; k <= G; ++k) {
        if (periodic_y) {
          f(i, -k, kz) = f(i, ny - k, kz);
          f(i, ny - 1 + k, kz) = f(i, k - 1, kz);
        } else {
          f(i, -k, kz) = bc[y_min] == BoundaryKind::inflow ? 2.0 * inflow_value - f(i, k - 1, kz) : f(i, k - 1, kz);
          f(i, ny - 1 + k, kz) = bc[y_max] == BoundaryKind::inflow ? 2.0 * inflow_value - f(i, ny - k, kz) : f(i, ny - k, kz);
        }
      }
  }
  if (!three_d) return;
  for (int j = -G; j < ny + G; ++j)
    for (int i = cb - G; i < ce + G; ++i)
      for (int k = 1; k <= G; ++k) {
        f(i, j, -k) = periodic_z ? f(i, j, nz - k) : f(i, j, k - 1);
        f(i, j, nz - 1 + k) = periodic_z ? f(i, j, k - 1) : f(i, j, nz - k);
      }
}

std::string RngKEpsilonCoefficients::describe() const {
  char line[320];
  std::snprintf(line, sizeof line,
                "RNG k-epsilon: C_mu %g, C1 %g, C2 %g, sigma_k %g, sigma_eps %g, eta_0 %g, beta %g; wall function kappa %g, E %g, "
                "y* >= %g; P <= %g eps",
                C_mu, C_1eps, C_2eps, sigma_k, sigma_eps, eta_0, beta, kappa, E, y_star_limit, production_limit);
  return line;
}

void RngKEpsilon::initialize(int nx, int ny, int nz, double U, double intensity, double length_scale, int i_first) {
  for (PaddedField* f : {&k, &epsilon, &nu_t_, &k_new_, &eps_new_, &scale_k_, &scale_eps_, &diff_k_, &diff_e_}) f->resize(nx, ny, nz, i_first);
  k_inflow = 1.5 * std::pow(intensity * U, 2);
  eps_inflow = length_scale_epsilon(coefficients, k_inflow, length_scale);
  k_floor = 1e-10 * U * U;
  eps_floor = length_scale_epsilon(coefficients, k_floor, length_scale);
  set_uniform(k_inflow, eps_inflow);
}

void RngKEpsilon::set_uniform(double k_value, double eps_value) {
  std::fill(k.a.begin(), k.a.end(), k_value);
  std::fill(epsilon.a.begin(), epsilon.a.end(), eps_value);
  const double nut = equilibrium_nu_t(coefficients, k_value, eps_value);
  std::fill(nu_t_.a.begin(), nu_t_.a.end(), nut);
}

void FlowSolver::State::turbulence_step() { turbulence.correct(*this); }

namespace {

// What a row of the k-epsilon update reads and writes (RngKEpsilon::correct, step 3).
struct KEpsilonRow {
  const RngKEpsilonCoefficients& co;
  const FlowSolver::State& s;
  const PaddedAxis &ax, &ay, &Z;
  const PaddedField &u, &v, &w, &tke, &dissipation, &gamma_k, &gamma_e;
  PaddedField &k_new, &eps_new, &scale_k, &scale_e;
  std::vector<double>&strain, &wall_nu;
  double k_floor, eps_floor, nu, dt;
};

// Step 3 in cell (i, j, kz) of a row whose x-face fluxes are in x_faces (convective k, eps and
// diffusive k, eps, each nx + 1 values from face 0): production, convection, explicit diffusion,
// the delta-form right-hand sides and their implicit sink scalings. WallCell: the cell is a wall
// cell (0 < d < its layer), so the scalable wall function sets P and the wall viscosity; the row
// pass computes every cell as if it were not, and the wall cells again after it.
template <ConvectionScheme S, bool ThreeD, bool WallCell>
[[gnu::always_inline]] inline void k_epsilon_cell(const KEpsilonRow& r, const double* x_faces, int i, int j, int kz) {
  const RngKEpsilonCoefficients& co = r.co;
  const FlowSolver::State& s = r.s;
  const PaddedAxis &ax = r.ax, &ay = r.ay, &Z = r.Z;
  const PaddedField &u = r.u, &v = r.v, &w = r.w, &tke = r.tke, &dissipation = r.dissipation;
  // The row's x-face values of the slab's faces [cb, ce], indexed by the global face.
  const int nf = s.nxl + 1;
  const double* conv_k = x_faces - s.cb;
  const double* conv_e = x_faces + nf - s.cb;
  const double* diff_k = x_faces + 2 * nf - s.cb;
  const double* diff_e = x_faces + 3 * nf - s.cb;
  const auto idx = static_cast<std::size_t>(s.cell(i, j, kz));
  const double dx = ax.size(i), dy = ay.size(j), dz = Z.size(kz);
  const double kk = std::max(tke(i, j, kz), r.k_floor), ee = std::max(dissipation(i, j, kz), r.eps_floor);
  // Velocity gradients at the cell centre.
  auto uc = [&](int a, int b, int c) __attribute__((always_inline)) { return 0.5 * (u(a, b, c) + u(a + 1, b, c)); };
  auto vc = [&](int a, int b, int c) __attribute__((always_inline)) { return 0.5 * (v(a, b, c) + v(a, b + 1, c)); };
  auto wc = [&](int a, int b, int c) __attribute__((always_inline)) { return 0.5 * (w(a, b, c) + w(a, b, c + 1)); };
  const double dudx = (u(i + 1, j, kz) - u(i, j, kz)) / dx, dvdy = (v(i, j + 1, kz) - v(i, j, kz)) / dy;
  const double dudy = (uc(i, j + 1, kz) - uc(i, j - 1, kz)) / (ay.centre(j + 1) - ay.centre(j - 1));
  const double dvdx = (vc(i + 1, j, kz) - vc(i - 1, j, kz)) / (ax.centre(i + 1) - ax.centre(i - 1));
  double S2 = 2.0 * (dudx * dudx + dvdy * dvdy) + (dudy + dvdx) * (dudy + dvdx);
  if constexpr (ThreeD) {
    const double dwdz = (w(i, j, kz + 1) - w(i, j, kz)) / dz;
    const double dudz = (uc(i, j, kz + 1) - uc(i, j, kz - 1)) / (Z.centre(kz + 1) - Z.centre(kz - 1));
    const double dvdz = (vc(i, j, kz + 1) - vc(i, j, kz - 1)) / (Z.centre(kz + 1) - Z.centre(kz - 1));
    const double dwdx = (wc(i + 1, j, kz) - wc(i - 1, j, kz)) / (ax.centre(i + 1) - ax.centre(i - 1));
    const double dwdy = (wc(i, j + 1, kz) - wc(i, j - 1, kz)) / (ay.centre(j + 1) - ay.centre(j - 1));
    S2 += 2.0 * dwdz * dwdz + (dudz + dwdx) * (dudz + dwdx) + (dvdz + dwdy) * (dvdz + dwdy);
  }
  r.strain[idx] = std::sqrt(S2);
  const RngCellSources src = rng_cell_sources(co, kk, ee, S2);
  double P = src.production;
  const double c2 = src.c2_star;
  bool wall = false;
  if constexpr (WallCell) {
    // Scalable wall function.
    const double d = s.wall_distance[idx];
    double ut = 0.0;
    if constexpr (ThreeD) {
      const Eigen::Vector3d rel(uc(i, j, kz) - s.wall_velocity[idx].x(), vc(i, j, kz) - s.wall_velocity[idx].y(), wc(i, j, kz) - s.wall_velocity_z[idx]);
      const Eigen::Vector3d n(s.wall_normal[idx].x(), s.wall_normal[idx].y(), s.wall_normal_z[idx]);
      ut = (rel - rel.dot(n) * n).norm();
    } else {
      const Eigen::Vector2d rel = Eigen::Vector2d(uc(i, j, kz), vc(i, j, kz)) - s.wall_velocity[idx];
      const Eigen::Vector2d n = s.wall_normal[idx];
      ut = (rel - rel.dot(n) * n).norm();
    }
    const WallFunction wf = scalable_wall_function(co, kk, d, r.nu, ut);
    P = wf.production;
    if (ut > 1e-12) r.wall_nu[idx] = wf.viscosity;
    wall = true;
  }
  // Convection with the new face velocities (TVD from the upwind side).
  auto flux_y = [&](const PaddedField& f, int face) __attribute__((always_inline)) {
    const double vf = v(i, face, kz);
    return vf * upwind_face<S>(vf, f(i, face - 2, kz), f(i, face - 1, kz), f(i, face, kz), f(i, face + 1, kz), ay.centre(face - 2),
                               ay.centre(face - 1), ay.centre(face), ay.centre(face + 1), ay.face(face));
  };
  auto flux_z = [&](const PaddedField& f, int face) __attribute__((always_inline)) {
    const double wf = w(i, j, face);
    return wf * upwind_face<S>(wf, f(i, j, face - 2), f(i, j, face - 1), f(i, j, face), f(i, j, face + 1), Z.centre(face - 2),
                               Z.centre(face - 1), Z.centre(face), Z.centre(face + 1), Z.face(face));
  };
  auto diffusion = [&](const PaddedField& f, const PaddedField& g, double fe, double fw) __attribute__((always_inline)) {
    const double fn = 0.5 * (g(i, j, kz) + g(i, j + 1, kz)) * (f(i, j + 1, kz) - f(i, j, kz)) / (ay.centre(j + 1) - ay.centre(j));
    const double fs = 0.5 * (g(i, j - 1, kz) + g(i, j, kz)) * (f(i, j, kz) - f(i, j - 1, kz)) / (ay.centre(j) - ay.centre(j - 1));
    double sum = (fe - fw) / dx + (fn - fs) / dy;
    if constexpr (ThreeD) {
      const double ft = 0.5 * (g(i, j, kz) + g(i, j, kz + 1)) * (f(i, j, kz + 1) - f(i, j, kz)) / (Z.centre(kz + 1) - Z.centre(kz));
      const double fb = 0.5 * (g(i, j, kz - 1) + g(i, j, kz)) * (f(i, j, kz) - f(i, j, kz - 1)) / (Z.centre(kz) - Z.centre(kz - 1));
      sum += (ft - fb) / dz;
    }
    return sum;
  };
  double ck = (conv_k[i + 1] - conv_k[i]) / dx + (flux_y(tke, j + 1) - flux_y(tke, j)) / dy;
  double ce = (conv_e[i + 1] - conv_e[i]) / dx + (flux_y(dissipation, j + 1) - flux_y(dissipation, j)) / dy;
  const double diffusion_k = diffusion(tke, r.gamma_k, diff_k[i + 1], diff_k[i]);
  const double diffusion_e = diffusion(dissipation, r.gamma_e, diff_e[i + 1], diff_e[i]);
  if constexpr (ThreeD) {
    ck += (flux_z(tke, kz + 1) - flux_z(tke, kz)) / dz;
    ce += (flux_z(dissipation, kz + 1) - flux_z(dissipation, kz)) / dz;
  }
  const double sk = ee / kk;                     // k sink rate [1/s]
  const double se = std::max(c2, 0.0) * ee / kk;  // eps sink rate; a negative C2* acts as a source
  const double extra_e = c2 < 0.0 ? -c2 * ee * ee / kk : 0.0;
  // Delta-form right-hand sides: dt (RHS at n) with the implicit sinks.
  const double dt = r.dt;
  r.k_new(i, j, kz) = dt * (-ck + diffusion_k + P - sk * kk);
  r.eps_new(i, j, kz) = wall ? 0.0 : dt * (-ce + diffusion_e + co.C_1eps * sk * P - se * ee + extra_e);
  r.scale_k(i, j, kz) = 1.0 + dt * sk;
  r.scale_e(i, j, kz) = 1.0 + dt * se;
}

// Step 3 for row j of plane kz: the x-face fluxes of k and eps first (the east face of cell i is
// the west face of cell i + 1), then every cell as a vector loop, then the wall cells again with
// the wall function. x_faces: 4 (nx + 1) values of the thread's scratch.
template <ConvectionScheme S, bool ThreeD>
[[gnu::always_inline]] inline void k_epsilon_row(const KEpsilonRow& r, double* x_faces, int j, int kz) {
  const FlowSolver::State& s = r.s;
  const PaddedAxis& ax = r.ax;
  const PaddedField &u = r.u, &tke = r.tke, &dissipation = r.dissipation, &gamma_k = r.gamma_k, &gamma_e = r.gamma_e;
  const int cb = s.cb, ce = s.ce, nf = s.nxl + 1;  // the slab's cells and x-faces
  double* conv_k = x_faces - cb;
  double* conv_e = x_faces + nf - cb;
  double* diff_k = x_faces + 2 * nf - cb;
  double* diff_e = x_faces + 3 * nf - cb;
#pragma omp simd
  for (int face = cb; face <= ce; ++face) {  // the face between cells face - 1 and face
    const double uf = u(face, j, kz);
    auto convective = [&](const PaddedField& f) __attribute__((always_inline)) {
      return uf * upwind_face<S>(uf, f(face - 2, j, kz), f(face - 1, j, kz), f(face, j, kz), f(face + 1, j, kz), ax.centre(face - 2),
                                 ax.centre(face - 1), ax.centre(face), ax.centre(face + 1), ax.face(face));
    };
    auto diffusive = [&](const PaddedField& f, const PaddedField& g) __attribute__((always_inline)) {
      return 0.5 * (g(face - 1, j, kz) + g(face, j, kz)) * (f(face, j, kz) - f(face - 1, j, kz)) / (ax.centre(face) - ax.centre(face - 1));
    };
    conv_k[face] = convective(tke);
    conv_e[face] = convective(dissipation);
    diff_k[face] = diffusive(tke, gamma_k);
    diff_e[face] = diffusive(dissipation, gamma_e);
  }
#pragma omp simd
  for (int i = cb; i < ce; ++i) k_epsilon_cell<S, ThreeD, false>(r, x_faces, i, j, kz);
  for (int i = cb; i < ce; ++i) {
    const double d = s.wall_distance[static_cast<std::size_t>(s.cell(i, j, kz))];
    const double layer = ThreeD ? std::cbrt(ax.size(i) * r.ay.size(j) * r.Z.size(kz)) : std::sqrt(ax.size(i) * r.ay.size(j));
    if (d > 0.0 && d < layer) k_epsilon_cell<S, ThreeD, true>(r, x_faces, i, j, kz);
  }
}

}  // namespace

OVERTAKE_CFD_LINE_CLONES void RngKEpsilon::correct(FlowSolver::State& s) {
  const RngKEpsilonCoefficients& co = coefficients;
  const FlowOptions& options = s.options;
  const int nx = s.nx, ny = s.ny, nz = s.nz;
  const bool three_d = s.three_d;
  const PaddedAxis &ax = s.ax, &ay = s.ay, &az = s.az;
  PaddedField &u = s.u, &v = s.v, &w = s.w;
  PaddedField& tke = k;
  PaddedField& dissipation = epsilon;
  PaddedField& k_new = k_new_;
  PaddedField& eps_new = eps_new_;
  const double dt = options.dt;
  const double nu = options.viscosity;
  const ConvectionScheme scheme = options.convection == ConvectionScheme::central ? ConvectionScheme::limited_linear : options.convection;
  const bool moving = std::any_of(s.bodies.begin(), s.bodies.end(), [](const Body& b) { return !b.placed || b.state.velocity.norm() > 0 || b.state.yaw_rate != 0; });
  if (moving || s.wall_distance.empty()) s.update_wall_cells();
  s.fill_ghosts(u, v);
  if (three_d) s.fill_ghosts_z(u, v, w);
  s.fill_scalar_ghosts(tke, k_inflow);
  s.fill_scalar_ghosts(dissipation, eps_inflow);

  // Production, wall values, convection, explicit diffusion of k^n and eps^n; the right-hand
  // sides go into k_new / eps_new, the implicit scaling into work (k) and nu_t's ghost-free
  // temporary (eps, reusing eps_new's companion below).
  PaddedField& scale_k = scale_k_;
  PaddedField& gamma = nu_t_;  // holds nu_t of the previous step; the diffusivities are formed from it
  std::vector<double>& wall_nu = wall_nu_;
  wall_nu.assign(static_cast<std::size_t>(s.nxl * ny * nz), 0.0);
  std::vector<double>& strain = strain_;
  strain.resize(static_cast<std::size_t>(s.nxl * ny * nz));
  PaddedField& scale_e = scale_eps_;
  PaddedField& gamma_k = diff_k_;
  PaddedField& gamma_e = diff_e_;
  const int kg = three_d ? 1 : 0;  // ghost layers of the diffusivities in z
  s.exchange_x(gamma, false);        // across ranks: nu_t beside the slab
  const int cb = s.cb, ce = s.ce;
#pragma omp parallel for collapse(2) schedule(static)
  for (int kz = -kg; kz < nz + kg; ++kz)
    for (int j = -1; j <= ny; ++j)
      for (int i = cb - 1; i <= ce; ++i) {
        const int ci = std::clamp(i, 0, nx - 1), cj = std::clamp(j, 0, ny - 1), ck = std::clamp(kz, 0, nz - 1);
        const double nt = gamma(ci, cj, ck);
        gamma_k(i, j, kz) = nu + nt / co.sigma_k;
        gamma_e(i, j, kz) = nu + nt / co.sigma_eps;
      }
  const KEpsilonRow row{co, s, ax, ay, az, u, v, w, tke, dissipation, gamma_k, gamma_e, k_new, eps_new, scale_k, scale_e,
                        strain, wall_nu, k_floor, eps_floor, nu, dt};
#pragma omp parallel for collapse(2) schedule(static)
  for (int kz = 0; kz < nz; ++kz)
    for (int j = 0; j < ny; ++j) {
      if (three_d) {
        switch (scheme) {
          case ConvectionScheme::upwind: k_epsilon_row<ConvectionScheme::upwind, true>(row, s.row_buffer(0), j, kz); break;
          case ConvectionScheme::van_leer: k_epsilon_row<ConvectionScheme::van_leer, true>(row, s.row_buffer(0), j, kz); break;
          default: k_epsilon_row<ConvectionScheme::limited_linear, true>(row, s.row_buffer(0), j, kz); break;
        }
      } else {
        switch (scheme) {
          case ConvectionScheme::upwind: k_epsilon_row<ConvectionScheme::upwind, false>(row, s.row_buffer(0), j, kz); break;
          case ConvectionScheme::van_leer: k_epsilon_row<ConvectionScheme::van_leer, false>(row, s.row_buffer(0), j, kz); break;
          default: k_epsilon_row<ConvectionScheme::limited_linear, false>(row, s.row_buffer(0), j, kz); break;
        }
      }
    }
  s.fill_scalar_ghosts(scale_k, 1.0);
  s.fill_scalar_ghosts(scale_e, 1.0);
  s.scalar_adi(k_new, gamma_k, scale_k, dt, true);
  s.scalar_adi(eps_new, gamma_e, scale_e, dt, true);
#pragma omp parallel for collapse(2) schedule(static)
  for (int kz = 0; kz < nz; ++kz)
    for (int j = 0; j < ny; ++j)
      for (int i = cb; i < ce; ++i) {
        const auto idx = static_cast<std::size_t>(s.cell(i, j, kz));
        const double d = s.wall_distance[idx];
        const double layer = three_d ? std::cbrt(ax.size(i) * ay.size(j) * az.size(kz)) : std::sqrt(ax.size(i) * ay.size(j));
        double kn = std::max(tke(i, j, kz) + k_new(i, j, kz), k_floor);
        double en = std::max(dissipation(i, j, kz) + eps_new(i, j, kz), eps_floor);
        if (d <= 0.0) {
          kn = k_inflow;
          en = eps_inflow;
        } else if (d < layer) {
          en = wall_epsilon(co, kn, d);
        }
        tke(i, j, kz) = kn;
        dissipation(i, j, kz) = en;
        double nut = 0.0;
        if (d > 0.0) {
          nut = realizable_nu_t(co, kn, en, strain[idx]);
        }
        nu_t_(i, j, kz) = nut;
        s.nu_eff(i, j, kz) = wall_nu[idx] > 0.0 ? wall_nu[idx] : nu + nut;
      }
}

}  // namespace overtake::cfd
