// Phase 4: pressure corrector (incremental projection in rotational form).
//
//   L phi = div u** / (beta dt),     u^{n+1} = u** - beta dt grad phi,
//   p^{n+1} = p^n + phi - nu div u**                (Timmermans, Minev & van de Vosse 1996)
// with beta = 2/3 (BDF2) or 1 (first step). L is the MAC Laplacian div(grad) on the stretched
// grid: zero normal gradient of phi where the normal velocity is prescribed (inflow, slip),
// phi = 0 on outflow faces, wrapped on periodic sides; with no outflow anywhere one cell is
// pinned to remove the constant. Each row is multiplied by its cell's area, which makes -L
// symmetric positive definite on the stretched grid: it is assembled once and factorized by
// CHOLMOD once per grid (pressure_solver.cpp); only the right-hand side changes. 3D: the same
// with the top and bottom neighbours (7 points) and rows scaled by the cell volume.
#include <cmath>
#include <stdexcept>
#include <utility>

#include "flow_state.hpp"
#include "overtake/cfd/pressure_operator.hpp"
#include "overtake/cfd/separable_solver.hpp"

namespace overtake::cfd {

namespace {

// The 1D operator of one axis as the 3D assembly below sees it along that axis (coefficients 1
// over the centre gap; the outflow side's half cell on the diagonal; the periodic wrap), and its
// cell sizes.
std::pair<Eigen::MatrixXd, Eigen::VectorXd> axis_operator(const PaddedAxis& a, bool periodic, bool outflow_min, bool outflow_max) {
  const int n = a.n;
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd sizes(n);
  for (int i = 0; i < n; ++i) {
    sizes[i] = a.size(i);
    for (int side = 0; side < 2; ++side) {
      const int ni = side == 0 ? i + 1 : i - 1;
      const double coef = 1.0 / std::fabs(a.centre(ni) - a.centre(i));
      if (ni >= 0 && ni < n) {
        d(i, i) += coef;
        d(i, ni) -= coef;
      } else if (periodic) {
        d(i, i) += coef;
        if (side == 0) {  // the pair's coefficient as the lower triangle holds it (from the last cell)
          d(i, 0) -= coef;
          d(0, i) -= coef;
        }
      } else if (side == 0 ? outflow_max : outflow_min) {
        d(i, i) += 1.0 / (0.5 * a.size(i));
      }
    }
  }
  return {d, sizes};
}

}  // namespace

PressureOperator pressure_operator(const Grid& grid, const std::array<BoundaryKind, 6>& bc) {
  if (bc[4] == BoundaryKind::outflow || bc[5] == BoundaryKind::outflow)
    throw std::invalid_argument("the pressure operator's z sides take slip, wall or periodic, not outflow");
  const bool periodic_x = bc[x_min] == BoundaryKind::periodic, periodic_y = bc[y_min] == BoundaryKind::periodic,
             periodic_z = bc[4] == BoundaryKind::periodic;
  PaddedAxis ax, ay, az;
  ax.build(grid.x, periodic_x);
  ay.build(grid.y, periodic_y);
  az.build(grid.z, periodic_z);
  const int nx = static_cast<int>(grid.nx()), ny = static_cast<int>(grid.ny()), nz = static_cast<int>(grid.nz());
  const bool three_d = !grid.is_2d();
  const int n = nx * ny * nz;
  auto cell = [&](int i, int j, int k) { return (k * ny + j) * nx + i; };
  PressureOperator op;
  op.n = n;
  std::vector<int>& rows = op.rows;
  std::vector<int>& cols = op.cols;
  std::vector<double>& vals = op.values;
  const std::size_t per_row = three_d ? 4 : 3;
  rows.reserve(per_row * static_cast<std::size_t>(n));
  cols.reserve(per_row * static_cast<std::size_t>(n));
  vals.reserve(per_row * static_cast<std::size_t>(n));
  const bool any_dirichlet = std::find(bc.begin(), bc.end(), BoundaryKind::outflow) != bc.end();
  const int pinned = any_dirichlet ? -1 : 0;
  std::vector<double> diag(static_cast<std::size_t>(n), 0.0);
  auto couple = [&](int a, int b, double coef) {
    diag[static_cast<std::size_t>(a)] += coef;
    if (a == pinned || b == pinned) return;
    if (a > b) {  // lower triangle only, each pair once
      rows.push_back(a);
      cols.push_back(b);
      vals.push_back(-coef);
    }
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int c = cell(i, j, k);
        const double dx = ax.size(i), dy = ay.size(j);
        // Face areas (per metre of depth in 2D); the row is scaled by the cell's volume.
        const double ax_face = three_d ? dy * az.size(k) : dy, ay_face = three_d ? dx * az.size(k) : dx;
        // East / west: face area over the centre gap.
        for (int side = 0; side < 2; ++side) {
          const int ni = side == 0 ? i + 1 : i - 1;
          if (ni >= 0 && ni < nx) {
            couple(c, cell(ni, j, k), ax_face / std::fabs(ax.centre(ni) - ax.centre(i)));
          } else if (periodic_x) {
            const int wi = (ni + nx) % nx;
            couple(c, cell(wi, j, k), ax_face / std::fabs(ax.centre(ni) - ax.centre(i)));
          } else if (bc[side == 0 ? x_max : x_min] == BoundaryKind::outflow) {
            diag[static_cast<std::size_t>(c)] += ax_face / (0.5 * dx);
          }
        }
        // North / south.
        for (int side = 0; side < 2; ++side) {
          const int nj = side == 0 ? j + 1 : j - 1;
          if (nj >= 0 && nj < ny) {
            couple(c, cell(i, nj, k), ay_face / std::fabs(ay.centre(nj) - ay.centre(j)));
          } else if (periodic_y) {
            const int wj = (nj + ny) % ny;
            couple(c, cell(i, wj, k), ay_face / std::fabs(ay.centre(nj) - ay.centre(j)));
          } else if (bc[side == 0 ? y_max : y_min] == BoundaryKind::outflow) {
            diag[static_cast<std::size_t>(c)] += ay_face / (0.5 * dy);
          }
        }
        if (!three_d) continue;
        // Top / bottom (slip or periodic: no Dirichlet pressure there).
        const double az_face = dx * dy;
        for (int side = 0; side < 2; ++side) {
          const int nk = side == 0 ? k + 1 : k - 1;
          if (nk >= 0 && nk < nz) {
            couple(c, cell(i, j, nk), az_face / std::fabs(az.centre(nk) - az.centre(k)));
          } else if (periodic_z) {
            couple(c, cell(i, j, (nk + nz) % nz), az_face / std::fabs(az.centre(nk) - az.centre(k)));
          }
        }
      }
  for (int c = 0; c < n; ++c) {
    rows.push_back(c);
    cols.push_back(c);
    vals.push_back(c == pinned ? 1.0 : diag[static_cast<std::size_t>(c)]);
  }
  return op;
}

SeparableOperators separable_operators(const Grid& grid, const std::array<BoundaryKind, 6>& bc) {
  if (std::find(bc.begin(), bc.end(), BoundaryKind::outflow) == bc.end())
    throw std::invalid_argument("the diagonalization pressure solver needs an outflow side (without one the operator is singular): use cholmod");
  if (bc[4] == BoundaryKind::outflow || bc[5] == BoundaryKind::outflow)
    throw std::invalid_argument("the pressure operator's z sides take slip, wall or periodic, not outflow");
  const bool periodic_x = bc[x_min] == BoundaryKind::periodic, periodic_y = bc[y_min] == BoundaryKind::periodic,
             periodic_z = bc[4] == BoundaryKind::periodic;
  SeparableOperators o;
  auto add = [&](const Axis& axis, bool periodic, bool lo, bool hi) {
    PaddedAxis a;
    a.build(axis, periodic);
    auto [d, h] = axis_operator(a, periodic, lo, hi);
    o.operators.push_back(std::move(d));
    o.sizes.push_back(std::move(h));
  };
  add(grid.x, periodic_x, bc[x_min] == BoundaryKind::outflow, bc[x_max] == BoundaryKind::outflow);
  add(grid.y, periodic_y, bc[y_min] == BoundaryKind::outflow, bc[y_max] == BoundaryKind::outflow);
  if (!grid.is_2d()) add(grid.z, periodic_z, false, false);
  o.lines_along_x = !periodic_x;
  return o;
}

void FlowSolver::State::assemble_pressure_operator() {
  const int n = nxl * ny * nz;
  rhs.assign(static_cast<std::size_t>(n), 0.0);
  const bool outflow = std::find(bc.begin(), bc.end(), BoundaryKind::outflow) != bc.end();
  use_separable = options.pressure_solver == PressureSolver::diagonalization ||
                  (options.pressure_solver == PressureSolver::automatic && outflow && (three_d || !periodic_x));
  const std::array<BoundaryKind, 6> sides{bc[0], bc[1], bc[2], bc[3], bc_z[0], bc_z[1]};
  if (comm != nullptr && !use_separable)
    throw std::invalid_argument("across ranks, the pressure is solved by diagonalization, which needs an outflow side");
  if (use_separable) {
    SeparableOperators o = separable_operators(grid, sides);
    separable.factorize(std::move(o.operators), std::move(o.sizes), o.lines_along_x, Slab{cb, ce}, comm);
    return;
  }
  const PressureOperator op = pressure_operator(grid, sides);
  pressure.factorize(op.n, op.rows, op.cols, op.values);
}

void FlowSolver::State::solve_projection(double bdt, double rotational_nu) {
  exchange_x(us, true);  // across ranks: the slab's east face, which the east neighbour predicted
  for (int k = 0; k < nz; ++k) {
    if (periodic_x)
      for (int j = 0; j < ny; ++j) us(nx, j, k) = us(0, j, k);
    if (periodic_y)
      for (int i = cb; i < ce; ++i) vs(i, ny, k) = vs(i, 0, k);
  }
  if (three_d && periodic_z)
    for (int j = 0; j < ny; ++j)
      for (int i = cb; i < ce; ++i) ws(i, j, nz) = ws(i, j, 0);
  // Right-hand side of -L phi = -div u** / (beta dt), volume-weighted like the operator; the
  // rotational form also takes nu div u** off the pressure.
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = cb; i < ce; ++i) {
        double div = (us(i + 1, j, k) - us(i, j, k)) / ax.size(i) + (vs(i, j + 1, k) - vs(i, j, k)) / ay.size(j);
        if (three_d) div += (ws(i, j, k + 1) - ws(i, j, k)) / az.size(k);
        const double weighted = -div * ax.size(i) * ay.size(j);  // per metre of depth in 2D
        rhs[static_cast<std::size_t>(cell(i, j, k))] = (three_d ? weighted * az.size(k) : weighted) / bdt;
        if (rotational_nu != 0.0) p(i, j, k) -= rotational_nu * div;
      }
  if (std::find(bc.begin(), bc.end(), BoundaryKind::outflow) == bc.end()) rhs[0] = 0.0;  // the pinned cell
  if (use_separable) separable.solve(rhs);
  else pressure.solve(rhs);
  if (comm == nullptr) return;
  // Across ranks: phi of the cells just west of the slab (the gradient at its first faces), from
  // the west neighbour's last column.
  constexpr int kPhiTag = 2;
  const auto columns = static_cast<std::size_t>(ny * nz);
  if (rank < ranks - 1) {
    std::vector<double>& east = halo_send;
    east.resize(columns);
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j) east[static_cast<std::size_t>(k * ny + j)] = rhs[static_cast<std::size_t>(cell(ce - 1, j, k))];
    comm->send(rank + 1, kPhiTag, east.data(), columns);
  }
  if (rank > 0) {
    phi_left.resize(columns);
    comm->receive(rank - 1, kPhiTag, phi_left.data(), columns);
  }
}

void FlowSolver::State::subtract_gradient(const PaddedField& from_u, const PaddedField& from_v, const PaddedField& from_w,
                                          PaddedField& to_u, PaddedField& to_v, PaddedField& to_w, double bdt) const {
  // to = from - bdt grad phi on every solved face and on outflow faces (phi = 0 beyond them);
  // prescribed faces keep their value. Reads phi only, so from and to may be the same field.
  auto phi = [&](int i, int j, int k) {
    return i < cb ? phi_left[static_cast<std::size_t>(k * ny + j)] : rhs[static_cast<std::size_t>(cell(i, j, k))];  // (i < cb: across ranks)
  };
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = fb; i < fe; ++i) {
        double value = from_u(i, j, k);
        if (u_unknown(i)) {
          const int wi = periodic_x ? (i - 1 + nx) % nx : i - 1;
          value -= bdt * (phi(i % nx, j, k) - phi(wi, j, k)) / (ax.centre(i) - ax.centre(i - 1));
        } else if (!periodic_x && bc[i == 0 ? x_min : x_max] == BoundaryKind::outflow) {
          const int c = i == 0 ? 0 : nx - 1;
          const double half = 0.5 * ax.size(c);
          value -= bdt * (i == 0 ? phi(c, j, k) / half : -phi(c, j, k) / half);
        }
        to_u(i, j, k) = value;
      }
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = cb; i < ce; ++i) {
        double value = from_v(i, j, k);
        if (v_unknown(j)) {
          const int sj = periodic_y ? (j - 1 + ny) % ny : j - 1;
          value -= bdt * (phi(i, j % ny, k) - phi(i, sj, k)) / (ay.centre(j) - ay.centre(j - 1));
        } else if (!periodic_y && bc[j == 0 ? y_min : y_max] == BoundaryKind::outflow) {
          const int c = j == 0 ? 0 : ny - 1;
          const double half = 0.5 * ay.size(c);
          value -= bdt * (j == 0 ? phi(i, c, k) / half : -phi(i, c, k) / half);
        }
        to_v(i, j, k) = value;
      }
  for (int k = 0; k < nz; ++k) {
    if (periodic_x)
      for (int j = 0; j < ny; ++j) to_u(nx, j, k) = to_u(0, j, k);
    if (periodic_y)
      for (int i = cb; i < ce; ++i) to_v(i, ny, k) = to_v(i, 0, k);
  }
  if (!three_d) return;
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = cb; i < ce; ++i) {
        double value = from_w(i, j, k);
        if (w_unknown(k)) {
          const int bk = periodic_z ? (k - 1 + nz) % nz : k - 1;
          value -= bdt * (phi(i, j, k % nz) - phi(i, j, bk)) / (az.centre(k) - az.centre(k - 1));
        }
        to_w(i, j, k) = value;
      }
  if (periodic_z)
    for (int j = 0; j < ny; ++j)
      for (int i = cb; i < ce; ++i) to_w(i, j, nz) = to_w(i, j, 0);
}

void FlowSolver::State::project_prediction(double beta) {
  // The same projection on the predicted velocity, leaving p alone: the outer corrector then
  // evaluates its explicit terms on a divergence-free field.
  const double bdt = beta * options.dt;
  solve_projection(bdt, 0.0);
  subtract_gradient(us, vs, ws, us, vs, ws, bdt);
}

void FlowSolver::State::pressure_corrector(double beta) {
  const double bdt = beta * options.dt;
  solve_projection(bdt, options.viscosity);
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = cb; i < ce; ++i) p(i, j, k) += rhs[static_cast<std::size_t>(cell(i, j, k))];
  // The corrected face velocities become u^{n+1}; u^n moves to u_old.
  std::swap(u_old.a, u.a);
  std::swap(v_old.a, v.a);
  std::swap(w_old.a, w.a);
  subtract_gradient(us, vs, ws, u, v, w, bdt);
  std::swap(eu_old.a, eu.a);
  std::swap(ev_old.a, ev.a);
  std::swap(ew_old.a, ew.a);
}

}  // namespace overtake::cfd
