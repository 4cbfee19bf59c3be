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
  for (BoundaryKind k : bc)
    if (k == BoundaryKind::wall) throw std::invalid_argument("wall boundaries are for the z sides (the ground) only");
  // z sides (3D): slip, periodic or wall (the moving ground).
  bc_z = options.z_boundaries;
  for (BoundaryKind k : bc_z)
    if (k != BoundaryKind::slip && k != BoundaryKind::periodic && k != BoundaryKind::wall)
      throw std::invalid_argument("the z sides take slip, periodic or wall boundaries");
  periodic_z = bc_z[0] == BoundaryKind::periodic;
  if (periodic_z != (bc_z[1] == BoundaryKind::periodic)) throw std::invalid_argument("periodic boundaries must come in pairs (z-min with z-max)");
}

bool FlowSolver::State::u_unknown(int i) const { return periodic_x ? (i >= 0 && i < nx) : (i >= 1 && i < nx); }
bool FlowSolver::State::v_unknown(int j) const { return periodic_y ? (j >= 0 && j < ny) : (j >= 1 && j < ny); }
bool FlowSolver::State::w_unknown(int k) const { return periodic_z ? (k >= 0 && k < nz) : (k >= 1 && k < nz); }

void FlowSolver::State::fill_ghosts(PaddedField& uu, PaddedField& vv) const {
  constexpr int G = PaddedField::kGhost;
  for (int kz = 0; kz < nz; ++kz) {
    // u: normal to x. Along x first.
    for (int j = 0; j < ny; ++j) {
      if (periodic_x) {
        uu(nx, j, kz) = uu(0, j, kz);
        for (int k = 1; k <= G; ++k) {
          uu(-k, j, kz) = uu(nx - k, j, kz);
          uu(nx + k, j, kz) = uu(k, j, kz);
        }
      } else {
        for (int k = 1; k <= G; ++k) {
          uu(-k, j, kz) = uu(0, j, kz);
          uu(nx + k, j, kz) = uu(nx, j, kz);
        }
      }
    }
    // u along y (tangential there).
    for (int i = -G; i <= nx + G; ++i) {
      for (int k = 1; k <= G; ++k) {
        if (periodic_y) {
          uu(i, -k, kz) = uu(i, ny - k, kz);
          uu(i, ny - 1 + k, kz) = uu(i, k - 1, kz);
          continue;
        }
        const double lo = uu(i, k - 1, kz), hi = uu(i, ny - k, kz);
        uu(i, -k, kz) = bc[y_min] == BoundaryKind::inflow ? 2.0 * inflow_u() - lo : lo;
        uu(i, ny - 1 + k, kz) = bc[y_max] == BoundaryKind::inflow ? 2.0 * inflow_u() - hi : hi;
      }
    }
    // v: normal to y. Along y first.
    for (int i = 0; i < nx; ++i) {
      if (periodic_y) {
        vv(i, ny, kz) = vv(i, 0, kz);
        for (int k = 1; k <= G; ++k) {
          vv(i, -k, kz) = vv(i, ny - k, kz);
          vv(i, ny + k, kz) = vv(i, k, kz);
        }
      } else {
        for (int k = 1; k <= G; ++k) {
          vv(i, -k, kz) = vv(i, 0, kz);
          vv(i, ny + k, kz) = vv(i, ny, kz);
        }
      }
    }
    // v along x (tangential there).
    for (int j = -G; j <= ny + G; ++j) {
      for (int k = 1; k <= G; ++k) {
        if (periodic_x) {
          vv(-k, j, kz) = vv(nx - k, j, kz);
          vv(nx - 1 + k, j, kz) = vv(k - 1, j, kz);
          continue;
        }
        const double lo = vv(k - 1, j, kz), hi = vv(nx - k, j, kz);
        vv(-k, j, kz) = bc[x_min] == BoundaryKind::inflow ? 2.0 * inflow_v() - lo : lo;
        vv(nx - 1 + k, j, kz) = bc[x_max] == BoundaryKind::inflow ? 2.0 * inflow_v() - hi : hi;
      }
    }
  }
}

void FlowSolver::State::fill_ghosts_z(PaddedField& uu, PaddedField& vv, PaddedField& ww) const {
  // Tangential u and v across z: wrapped, copied (slip: zero shear), or mirrored about the wall's
  // velocity (wall: u = U_wall on the face).
  constexpr int G = PaddedField::kGhost;
  for (int c = 0; c < 2; ++c) {
    PaddedField& ff = c == 0 ? uu : vv;
    const double wall = options.wall_velocity[c];
    const bool wall_lo = bc_z[0] == BoundaryKind::wall, wall_hi = bc_z[1] == BoundaryKind::wall;
    for (int j = -G; j < ff.nj + G; ++j)
      for (int i = -G; i < ff.ni + G; ++i)
        for (int k = 1; k <= G; ++k) {
          if (periodic_z) {
            ff(i, j, -k) = ff(i, j, nz - k);
            ff(i, j, nz - 1 + k) = ff(i, j, k - 1);
            continue;
          }
          const double lo = ff(i, j, k - 1), hi = ff(i, j, nz - k);
          ff(i, j, -k) = wall_lo ? 2.0 * wall - lo : lo;
          ff(i, j, nz - 1 + k) = wall_hi ? 2.0 * wall - hi : hi;
        }
  }
  // w: normal to z (the boundary faces are w = 0 on slip and wall sides, or wrapped).
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (periodic_z) {
        ww(i, j, nz) = ww(i, j, 0);
        for (int k = 1; k <= G; ++k) {
          ww(i, j, -k) = ww(i, j, nz - k);
          ww(i, j, nz + k) = ww(i, j, k);
        }
      } else {
        for (int k = 1; k <= G; ++k) {
          ww(i, j, -k) = ww(i, j, 0);
          ww(i, j, nz + k) = ww(i, j, nz);
        }
      }
    }
  // w along x and y (tangential there): the freestream has no z component, so an inflow side
  // mirrors it about zero.
  for (int kz = -G; kz <= nz + G; ++kz) {
    for (int j = 0; j < ny; ++j)
      for (int k = 1; k <= G; ++k) {
        if (periodic_x) {
          ww(-k, j, kz) = ww(nx - k, j, kz);
          ww(nx - 1 + k, j, kz) = ww(k - 1, j, kz);
          continue;
        }
        const double lo = ww(k - 1, j, kz), hi = ww(nx - k, j, kz);
        ww(-k, j, kz) = bc[x_min] == BoundaryKind::inflow ? -lo : lo;
        ww(nx - 1 + k, j, kz) = bc[x_max] == BoundaryKind::inflow ? -hi : hi;
      }
    for (int i = -G; i < nx + G; ++i)
      for (int k = 1; k <= G; ++k) {
        if (periodic_y) {
          ww(i, -k, kz) = ww(i, ny - k, kz);
          ww(i, ny - 1 + k, kz) = ww(i, k - 1, kz);
          continue;
        }
        const double lo = ww(i, k - 1, kz), hi = ww(i, ny - k, kz);
        ww(i, -k, kz) = bc[y_min] == BoundaryKind::inflow ? -lo : lo;
        ww(i, ny - 1 + k, kz) = bc[y_max] == BoundaryKind::inflow ? -hi : hi;
      }
  }
}

void FlowSolver::State::fill_viscosity_ghosts() {
  constexpr int G = PaddedField::kGhost;
  for (int kz = 0; kz < nz; ++kz) {
    for (int j = 0; j < ny; ++j)
      for (int k = 1; k <= G; ++k) {
        nu_eff(-k, j, kz) = periodic_x ? nu_eff(nx - k, j, kz) : nu_eff(0, j, kz);
        nu_eff(nx - 1 + k, j, kz) = periodic_x ? nu_eff(k - 1, j, kz) : nu_eff(nx - 1, j, kz);
      }
    for (int i = -G; i < nx + G; ++i)
      for (int k = 1; k <= G; ++k) {
        nu_eff(i, -k, kz) = periodic_y ? nu_eff(i, ny - k, kz) : nu_eff(i, 0, kz);
        nu_eff(i, ny - 1 + k, kz) = periodic_y ? nu_eff(i, k - 1, kz) : nu_eff(i, ny - 1, kz);
      }
  }
  if (!three_d) return;
  for (int j = -G; j < ny + G; ++j)
    for (int i = -G; i < nx + G; ++i)
      for (int k = 1; k <= G; ++k) {
        nu_eff(i, j, -k) = periodic_z ? nu_eff(i, j, nz - k) : nu_eff(i, j, k - 1);
        nu_eff(i, j, nz - 1 + k) = periodic_z ? nu_eff(i, j, k - 1) : nu_eff(i, j, nz - k);
      }
}

}  // namespace overtake::cfd
