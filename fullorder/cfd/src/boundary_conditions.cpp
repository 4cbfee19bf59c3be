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

namespace {
constexpr int kHaloTag = 1;
}  // namespace

void FlowSolver::State::exchange_x(PaddedField& f, bool x_faces) const {
  if (comm == nullptr) return;
  constexpr int G = PaddedField::kGhost;
  const int gk = f.nk > 1 ? G : 0;
  const auto rows = static_cast<std::size_t>((f.nj + 2 * G) * (f.nk + 2 * gk));  // every row, ghost rows included
  // The west neighbour's last G columns of cells or faces; the east neighbour's first G (cells)
  // or G + 1 (faces: its first face is this slab's east face).
  const int west = G, east = x_faces ? G + 1 : G;
  const int first = f.i_first - G;  // the i of each row's first value
  auto pack = [&](int i0, int width) {
    halo_send.resize(rows * static_cast<std::size_t>(width));
    for (std::size_t r = 0; r < rows; ++r)
      for (int c = 0; c < width; ++c)
        halo_send[r * static_cast<std::size_t>(width) + static_cast<std::size_t>(c)] = f.a[r * f.row + static_cast<std::size_t>(i0 - first + c)];
  };
  auto unpack = [&](int i0, int width) {
    for (std::size_t r = 0; r < rows; ++r)
      for (int c = 0; c < width; ++c)
        f.a[r * f.row + static_cast<std::size_t>(i0 - first + c)] = halo_receive[r * static_cast<std::size_t>(width) + static_cast<std::size_t>(c)];
  };
  const bool has_west = rank > 0, has_east = rank < ranks - 1;
  if (has_west) {
    pack(cb, east);  // what the west neighbour takes as its east columns
    comm->send(rank - 1, kHaloTag, halo_send.data(), halo_send.size());
  }
  if (has_east) {
    pack(ce - G, west);
    comm->send(rank + 1, kHaloTag, halo_send.data(), halo_send.size());
  }
  if (has_east) {
    halo_receive.resize(rows * static_cast<std::size_t>(east));
    comm->receive(rank + 1, kHaloTag, halo_receive.data(), halo_receive.size());
    unpack(ce, east);
  }
  if (has_west) {
    halo_receive.resize(rows * static_cast<std::size_t>(west));
    comm->receive(rank - 1, kHaloTag, halo_receive.data(), halo_receive.size());
    unpack(cb - G, west);
  }
}

void FlowSolver::State::fill_ghosts(PaddedField& uu, PaddedField& vv) const {
  // Across ranks the x sides of a slab are the domain's only on the first and last rank; the cut
  // sides take the neighbours' values, before the y ghosts are filled over every column.
  constexpr int G = PaddedField::kGhost;
  // u: normal to x. Along x first.
  for (int kz = 0; kz < nz; ++kz)
    for (int j = 0; j < ny; ++j) {
      if (periodic_x) {
        uu(nx, j, kz) = uu(0, j, kz);
        for (int k = 1; k <= G; ++k) {
          uu(-k, j, kz) = uu(nx - k, j, kz);
          uu(nx + k, j, kz) = uu(k, j, kz);
        }
      } else {
        for (int k = 1; k <= G; ++k) {
          if (x_min_here) uu(-k, j, kz) = uu(0, j, kz);
          if (x_max_here) uu(nx + k, j, kz) = uu(nx, j, kz);
        }
      }
    }
  exchange_x(uu, true);
  // u along y (tangential there).
  for (int kz = 0; kz < nz; ++kz)
    for (int i = cb - G; i <= ce + G; ++i) {
      for (int k = 1; k <= G; ++k) {
        if (periodic_y) {
          uu(i, -k, kz) = uu(i, ny - k, kz);
          uu(i, ny - 1 + k, kz) = uu(i, k - 1, kz);
          continue;
        }
        const double lo = uu(i, k - 1, kz), hi = uu(i, ny - k, kz);
        uu(i, -k, kz) = bc[y_min] == BoundaryKind::inflow ? 2.0 * inflow_u(i) - lo : lo;
        uu(i, ny - 1 + k, kz) = bc[y_max] == BoundaryKind::inflow ? 2.0 * inflow_u(i) - hi : hi;
      }
    }
  // v: normal to y. Along y first.
  for (int kz = 0; kz < nz; ++kz)
    for (int i = cb; i < ce; ++i) {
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
  exchange_x(vv, false);
  // v along x (tangential there).
  for (int kz = 0; kz < nz; ++kz)
    for (int j = -G; j <= ny + G; ++j) {
      for (int k = 1; k <= G; ++k) {
        if (periodic_x) {
          vv(-k, j, kz) = vv(nx - k, j, kz);
          vv(nx - 1 + k, j, kz) = vv(k - 1, j, kz);
          continue;
        }
        const double lo = vv(k - 1, j, kz), hi = vv(nx - k, j, kz);
        if (x_min_here) vv(-k, j, kz) = bc[x_min] == BoundaryKind::inflow ? 2.0 * inflow_v_face(0) - lo : lo;
        if (x_max_here) vv(nx - 1 + k, j, kz) = bc[x_max] == BoundaryKind::inflow ? 2.0 * inflow_v_face(nx) - hi : hi;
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
      for (int i = ff.i_first - G; i < ff.i_first + ff.ni + G; ++i)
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
    for (int i = cb; i < ce; ++i) {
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
  for (int kz = -G; kz <= nz + G; ++kz)
    for (int j = 0; j < ny; ++j)
      for (int k = 1; k <= G; ++k) {
        if (periodic_x) {
          ww(-k, j, kz) = ww(nx - k, j, kz);
          ww(nx - 1 + k, j, kz) = ww(k - 1, j, kz);
          continue;
        }
        const double lo = ww(k - 1, j, kz), hi = ww(nx - k, j, kz);
        if (x_min_here) ww(-k, j, kz) = bc[x_min] == BoundaryKind::inflow ? -lo : lo;
        if (x_max_here) ww(nx - 1 + k, j, kz) = bc[x_max] == BoundaryKind::inflow ? -hi : hi;
      }
  exchange_x(ww, false);
  for (int kz = -G; kz <= nz + G; ++kz)
    for (int i = cb - G; i < ce + G; ++i)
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

void FlowSolver::State::fill_viscosity_ghosts() {
  constexpr int G = PaddedField::kGhost;
  for (int kz = 0; kz < nz; ++kz)
    for (int j = 0; j < ny; ++j)
      for (int k = 1; k <= G; ++k) {
        if (x_min_here) nu_eff(-k, j, kz) = periodic_x ? nu_eff(nx - k, j, kz) : nu_eff(0, j, kz);
        if (x_max_here) nu_eff(nx - 1 + k, j, kz) = periodic_x ? nu_eff(k - 1, j, kz) : nu_eff(nx - 1, j, kz);
      }
  exchange_x(nu_eff, false);
  for (int kz = 0; kz < nz; ++kz)
    for (int i = cb - G; i < ce + G; ++i)
      for (int k = 1; k <= G; ++k) {
        nu_eff(i, -k, kz) = periodic_y ? nu_eff(i, ny - k, kz) : nu_eff(i, 0, kz);
        nu_eff(i, ny - 1 + k, kz) = periodic_y ? nu_eff(i, k - 1, kz) : nu_eff(i, ny - 1, kz);
      }
  if (!three_d) return;
  for (int j = -G; j < ny + G; ++j)
    for (int i = cb - G; i < ce + G; ++i)
      for (int k = 1; k <= G; ++k) {
        nu_eff(i, j, -k) = periodic_z ? nu_eff(i, j, nz - k) : nu_eff(i, j, k - 1);
        nu_eff(i, j, nz - 1 + k) = periodic_z ? nu_eff(i, j, k - 1) : nu_eff(i, j, nz - k);
      }
}

// The ambient flow at the boundaries and its source (FlowOptions::ambient_wind).
void FlowSolver::State::build_ambient() {
  const std::size_t nf = static_cast<std::size_t>(nx + 1 + 2 * PaddedField::kGhost);
  const std::size_t nc = static_cast<std::size_t>(nx + 2 * PaddedField::kGhost);
  ambient_u_face.assign(nf, options.freestream.x());
  ambient_v_face.assign(nf, options.freestream.y());
  ambient_v_centre.assign(nc, options.freestream.y());
  source_u_face.assign(nf, 0.0);
  source_v_centre.assign(nc, 0.0);
  source_v_centre_corrector.assign(nc, 0.0);
  ambient_u_face_old = ambient_u_face;
  ambient_v_face_old = ambient_v_face;
  ambient_v_centre_old = ambient_v_centre;
  ambient_source = false;
  if (!options.ambient_wind) return;  // (3D: U_a varies along x only, as in 2D; w_a = 0)
  // The values at the current time (initialize_ambient, and the ghosts before the first step).
  constexpr int G = PaddedField::kGhost;
  const double Uf = options.ambient_frame_speed;
  for (int f = -G; f <= nx + G; ++f) {
    const Eigen::Vector2d wind = options.ambient_wind(ax.face(f) + Uf * time, time);
    ambient_u_face[static_cast<std::size_t>(f + G)] = wind.x() - Uf;
    ambient_v_face[static_cast<std::size_t>(f + G)] = wind.y();
  }
  for (int c = -G; c < nx + G; ++c)
    ambient_v_centre[static_cast<std::size_t>(c + G)] = options.ambient_wind(ax.centre(c) + Uf * time, time).y();
  ambient_u_face_old = ambient_u_face;
  ambient_v_face_old = ambient_v_face;
  ambient_v_centre_old = ambient_v_centre;
}

// The source makes the ambient flow an exact solution of the discrete equations where nothing
// disturbs it: S = U_a^{n+1} - base(U_a) - beta dt E(U_a), with base the time difference's old
// levels ((4 U^n - U^{n-1}) / 3 for BDF2, U^n for backward Euler) and E the solver's explicit
// convection of U_a, extrapolated (2 E^n - E^{n-1}) in the predictor and at the new level in the
// corrector, as the predictor uses them. U_a varies along x only and its u is constant in x, so
// E(U_a) is the x-convection of its v: a 1D evaluation per column. Without it, a wind zone
// carried in from the inflow side by the scheme itself smears over the coarse outer cells.
void FlowSolver::State::update_ambient(bool bdf2) {
  if (!options.ambient_wind) return;
  constexpr int G = PaddedField::kGhost;
  const double Uf = options.ambient_frame_speed, dt = options.dt;
  const double beta = bdf2 ? 2.0 / 3.0 : 1.0;
  const double t1 = time + dt, t0 = time, tm = time - dt;
  const auto nf = static_cast<std::size_t>(nx + 1 + 2 * G), nc = static_cast<std::size_t>(nx + 2 * G);
  auto at_faces = [&](double t, std::vector<double>& u_out, std::vector<double>& v_out) {
    u_out.resize(nf);
    v_out.resize(nf);
    for (int f = -G; f <= nx + G; ++f) {
      const Eigen::Vector2d wind = options.ambient_wind(ax.face(f) + Uf * t, t);
      u_out[static_cast<std::size_t>(f + G)] = wind.x() - Uf;
      v_out[static_cast<std::size_t>(f + G)] = wind.y();
    }
  };
  auto at_centres = [&](double t, std::vector<double>& v_out) {
    v_out.resize(nc);
    for (int c = -G; c < nx + G; ++c) v_out[static_cast<std::size_t>(c + G)] = options.ambient_wind(ax.centre(c) + Uf * t, t).y();
  };
  // E of the ambient v at the centres, with the solver's ghost rule on the x sides (mirrored
  // about the side's value where it is an inflow, copied where an outflow).
  auto convection = [&](const std::vector<double>& v_c, const std::vector<double>& u_f, const std::vector<double>& v_f,
                        std::vector<double>& e) {
    std::vector<double> vv(v_c);
    auto cell = [&](int c) -> double& { return vv[static_cast<std::size_t>(c + G)]; };
    if (!periodic_x)
      for (int k = 1; k <= G; ++k) {
        cell(-k) = bc[x_min] == BoundaryKind::inflow ? 2.0 * v_f[static_cast<std::size_t>(G)] - cell(k - 1) : cell(k - 1);
        cell(nx - 1 + k) = bc[x_max] == BoundaryKind::inflow ? 2.0 * v_f[static_cast<std::size_t>(nx + G)] - cell(nx - k)
                                                             : cell(nx - k);
      }
    e.assign(nc, 0.0);
    const ConvectionScheme scheme = options.convection;
    for (int i = 0; i < nx; ++i) {
      const double xe = ax.face(i + 1), xw = ax.face(i);
      const double ua_e = u_f[static_cast<std::size_t>(i + 1 + G)], ua_w = u_f[static_cast<std::size_t>(i + G)];
      const double phi_e = ua_e >= 0.0 ? interpolate_face(scheme, cell(i - 1), cell(i), cell(i + 1), ax.centre(i - 1), ax.centre(i),
                                                          ax.centre(i + 1), xe)
                                       : interpolate_face(scheme, cell(i + 2), cell(i + 1), cell(i), ax.centre(i + 2), ax.centre(i + 1),
                                                          ax.centre(i), xe);
      const double phi_w = ua_w >= 0.0 ? interpolate_face(scheme, cell(i - 2), cell(i - 1), cell(i), ax.centre(i - 2), ax.centre(i - 1),
                                                          ax.centre(i), xw)
                                       : interpolate_face(scheme, cell(i + 1), cell(i), cell(i - 1), ax.centre(i + 1), ax.centre(i),
                                                          ax.centre(i - 1), xw);
      e[static_cast<std::size_t>(i + G)] = -(ua_e * phi_e - ua_w * phi_w) / ax.size(i);
    }
  };
  std::vector<double> u1f, v1f, v1c, u0f, v0f, v0c, umf, vmf, vmc, e1, e0, em;
  at_faces(t1, u1f, v1f);
  at_centres(t1, v1c);
  at_faces(t0, u0f, v0f);
  at_centres(t0, v0c);
  at_faces(tm, umf, vmf);
  at_centres(tm, vmc);
  convection(v1c, u1f, v1f, e1);
  convection(v0c, u0f, v0f, e0);
  convection(vmc, umf, vmf, em);
  ambient_u_face = u1f, ambient_v_face = v1f, ambient_v_centre = v1c;
  ambient_u_face_old = u0f, ambient_v_face_old = v0f, ambient_v_centre_old = v0c;
  source_u_face.assign(nf, 0.0);
  source_v_centre.assign(nc, 0.0);
  source_v_centre_corrector.assign(nc, 0.0);
  ambient_source = false;
  for (std::size_t f = 0; f < nf; ++f) {
    const double base = bdf2 ? (4.0 * u0f[f] - umf[f]) / 3.0 : u0f[f];
    source_u_face[f] = u1f[f] - base;  // E(U_a) has no u part
    ambient_source = ambient_source || source_u_face[f] != 0.0;
  }
  for (std::size_t c = 0; c < nc; ++c) {
    const double base = bdf2 ? (4.0 * v0c[c] - vmc[c]) / 3.0 : v0c[c];
    const double e_pred = bdf2 ? 2.0 * e0[c] - em[c] : e0[c];
    source_v_centre[c] = v1c[c] - base - beta * dt * e_pred;
    source_v_centre_corrector[c] = v1c[c] - base - beta * dt * e1[c];
    ambient_source = ambient_source || source_v_centre[c] != 0.0 || source_v_centre_corrector[c] != 0.0;
  }
}

}  // namespace overtake::cfd
