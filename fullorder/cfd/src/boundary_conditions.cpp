// Boundary conditions through ghost values, and the face interpolation of the convection schemes.
//
// Velocity ghosts on the two ghost layers of every side:
//   periodic   wrapped from the opposite side
//   inflow     tangential component mirrored about the freestream value (Dirichlet at the face:
//              u_g = 2 U_inf - u_1); the normal component is the boundary face itself
//   outflow    zero gradient (u_g = u_1)
//   slip       zero shear (u_g = u_1); the normal component is zero on the boundary face
// Pressure: zero normal gradient where the velocity is prescribed (inflow, slip), p = 0 on
// outflow faces (see pressure_corrector.cpp).
#include <algorithm>
#include <cmath>

#include "flow_state.hpp"
#include "overtake/base/error.hpp"

namespace overtake::cfd {

void PaddedAxis::build(const Axis& axis, bool periodic) {
  n = static_cast<int>(axis.cells());
  faces.assign(static_cast<std::size_t>(n + 1 + 2 * kGhost), 0.0);
  centres.assign(static_cast<std::size_t>(n + 2 * kGhost), 0.0);
  const double length = axis.max() - axis.min();
  for (int f = 0; f <= n; ++f) faces[static_cast<std::size_t>(f + kGhost)] = axis.face(static_cast<std::size_t>(f));
  for (int k = 1; k <= kGhost; ++k) {
    if (periodic) {
      faces[static_cast<std::size_t>(kGhost - k)] = axis.face(static_cast<std::size_t>(n - k)) - length;
      faces[static_cast<std::size_t>(n + kGhost + k)] = axis.face(static_cast<std::size_t>(k)) + length;
    } else {
      faces[static_cast<std::size_t>(kGhost - k)] = 2.0 * axis.face(0) - axis.face(static_cast<std::size_t>(k));
      faces[static_cast<std::size_t>(n + kGhost + k)] =
          2.0 * axis.face(static_cast<std::size_t>(n)) - axis.face(static_cast<std::size_t>(n - k));
    }
  }
  for (std::size_t c = 0; c < centres.size(); ++c) centres[c] = 0.5 * (faces[c] + faces[c + 1]);
}

void FlowSolver::State::build_boundaries() {
  if (options.boundaries) {
    bc = *options.boundaries;
  } else {
    // Inflow where the freestream enters, outflow where it leaves, slip where it is parallel.
    const double eps = 1e-9 * std::max(1.0, options.freestream.norm());
    auto kind = [&](double normal_component_into_domain) {
      if (normal_component_into_domain > eps) return BoundaryKind::inflow;
      if (normal_component_into_domain < -eps) return BoundaryKind::outflow;
      return BoundaryKind::slip;
    };
    bc[x_min] = kind(options.freestream.x());
    bc[x_max] = kind(-options.freestream.x());
    bc[y_min] = kind(options.freestream.y());
    bc[y_max] = kind(-options.freestream.y());
  }
  periodic_x = bc[x_min] == BoundaryKind::periodic;
  periodic_y = bc[y_min] == BoundaryKind::periodic;
  if (periodic_x != (bc[x_max] == BoundaryKind::periodic) || periodic_y != (bc[y_max] == BoundaryKind::periodic))
    throw std::invalid_argument("periodic boundaries must come in pairs (x-min with x-max, y-min with y-max)");
}

bool FlowSolver::State::u_unknown(int i) const { return periodic_x ? (i >= 0 && i < nx) : (i >= 1 && i < nx); }
bool FlowSolver::State::v_unknown(int j) const { return periodic_y ? (j >= 0 && j < ny) : (j >= 1 && j < ny); }

void FlowSolver::State::fill_ghosts(PaddedField& uu, PaddedField& vv) const {
  constexpr int G = PaddedField::kGhost;
  // u: normal to x. Along x first.
  for (int j = 0; j < ny; ++j) {
    if (periodic_x) {
      uu(nx, j) = uu(0, j);
      for (int k = 1; k <= G; ++k) {
        uu(-k, j) = uu(nx - k, j);
        uu(nx + k, j) = uu(k, j);
      }
    } else {
      for (int k = 1; k <= G; ++k) {
        uu(-k, j) = uu(0, j);
        uu(nx + k, j) = uu(nx, j);
      }
    }
  }
  // u along y (tangential there).
  for (int i = -G; i <= nx + G; ++i) {
    for (int k = 1; k <= G; ++k) {
      if (periodic_y) {
        uu(i, -k) = uu(i, ny - k);
        uu(i, ny - 1 + k) = uu(i, k - 1);
        continue;
      }
      const double lo = uu(i, k - 1), hi = uu(i, ny - k);
      uu(i, -k) = bc[y_min] == BoundaryKind::inflow ? 2.0 * inflow_u() - lo : lo;
      uu(i, ny - 1 + k) = bc[y_max] == BoundaryKind::inflow ? 2.0 * inflow_u() - hi : hi;
    }
  }
  // v: normal to y. Along y first.
  for (int i = 0; i < nx; ++i) {
    if (periodic_y) {
      vv(i, ny) = vv(i, 0);
      for (int k = 1; k <= G; ++k) {
        vv(i, -k) = vv(i, ny - k);
        vv(i, ny + k) = vv(i, k);
      }
    } else {
      for (int k = 1; k <= G; ++k) {
        vv(i, -k) = vv(i, 0);
        vv(i, ny + k) = vv(i, ny);
      }
    }
  }
  // v along x (tangential there).
  for (int j = -G; j <= ny + G; ++j) {
    for (int k = 1; k <= G; ++k) {
      if (periodic_x) {
        vv(-k, j) = vv(nx - k, j);
        vv(nx - 1 + k, j) = vv(k - 1, j);
        continue;
      }
      const double lo = vv(k - 1, j), hi = vv(nx - k, j);
      vv(-k, j) = bc[x_min] == BoundaryKind::inflow ? 2.0 * inflow_v() - lo : lo;
      vv(nx - 1 + k, j) = bc[x_max] == BoundaryKind::inflow ? 2.0 * inflow_v() - hi : hi;
    }
  }
}

void FlowSolver::State::fill_viscosity_ghosts() {
  constexpr int G = PaddedField::kGhost;
  for (int j = 0; j < ny; ++j)
    for (int k = 1; k <= G; ++k) {
      nu_eff(-k, j) = periodic_x ? nu_eff(nx - k, j) : nu_eff(0, j);
      nu_eff(nx - 1 + k, j) = periodic_x ? nu_eff(k - 1, j) : nu_eff(nx - 1, j);
    }
  for (int i = -G; i < nx + G; ++i)
    for (int k = 1; k <= G; ++k) {
      nu_eff(i, -k) = periodic_y ? nu_eff(i, ny - k) : nu_eff(i, 0);
      nu_eff(i, ny - 1 + k) = periodic_y ? nu_eff(i, k - 1) : nu_eff(i, ny - 1);
    }
}

}  // namespace overtake::cfd
