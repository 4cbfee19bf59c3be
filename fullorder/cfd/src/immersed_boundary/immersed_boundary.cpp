// Phases 1, 3 and 5: moving bodies, direct forcing, and the loads on the bodies.
//
// Direct forcing (Fadlun et al. 2000; Uhlmann 2005) with a smooth solid fraction: at every
// velocity face x_f, with d the signed distance to the body outline (negative inside) and
// Delta = sqrt(cell area) the local cell size,
//   alpha = clamp(1/2 - d / Delta, 0, 1)
// (the area fraction that a straight wall parallel to a grid line cuts from a square cell;
// FlowOptions::interface_kernel and interface_width choose a wider band and a smooth step
// s^2 (3 - 2 s) of the same s = clamp(1/2 - d / (w Delta), 0, 1), or `area`: the exact fraction
// that a straight wall of any direction cuts from the face's dx x dy control volume, with the
// wall's normal from the distance raster: wall_area_fraction, outline.hpp), and the predicted velocity is
// blended toward the body's rigid-body velocity u_b = V + omega x r at that point:
//   u** = u* + alpha (u_b - u*),        f = alpha (u_b - u*) / (beta dt)
// Because alpha varies continuously with the body's position, a face that a moving body uncovers
// changes gradually from solid to fluid, as long as it takes a few steps to cross the band: the
// relaxation toward u_b is a fraction alpha per step, so at small dt a face snaps to u_b as soon
// as it enters the band and the "freshly cleared cell" impulses of sharp-interface methods
// (Seo & Mittal 2011) come back: the drag noise of a moving body grows as dt falls (docs/cfd.md,
// the Galilean check).
// Load on body k (Uhlmann 2005, eq. 19), per metre of depth in 2D:
//   F = -rho sum(f V_f) + rho sum(alpha V_f a_b),   M = -rho sum(r x f V_f) + rho sum(alpha V_f r x a_b)
// the second terms being the rate of change of the momentum of the fluid carried inside the body.
// The signed distance comes from a body-fixed raster computed once (bilinear lookup per face).
//
// InterfaceKernel::markers (Uhlmann 2005, J. Comput. Phys. 209: 448) replaces the solid fraction
// by Lagrangian markers X_l, laid out along the outline at one cell's spacing and moved a
// fraction r_d of a cell into the body (Breugem 2012, J. Comput. Phys. 231: 4469: a diffuse
// kernel makes the body look about that much thicker). Each forcing interpolates the predicted
// velocity to the markers and spreads the slip back,
//   U_l = sum_f w_lf u*_f,   u*_f += sum_l w_lf (V_l / V_f) (u_b(X_l) - U_l),
//   w_lf = phi((x_f - X_l) / h_x) phi((y_f - Y_l) / h_y),
// with V_l the marker's arc length times the cell size, `marker_passes` times (multi-direct
// forcing, Luo et al. 2007: neighbouring kernels overlap, so one pass leaves part of the slip).
// phi is Roma et al.'s three-cell delta averaged over one cell (Yang, Zhang, Li & Balaras 2009,
// J. Comput. Phys. 228: 7821): four cells wide, with a continuous slope. The constraint is an
// equality at points that move continuously, so it neither sharpens as dt falls nor depends on
// where the body sits in a cell the way the solid fraction does; measured (docs/cfd.md, the
// Galilean check): the steady Re = 40 cylinder moving across the grid keeps its drag to 0.07 %
// from dt 0.02 to 0.005, where the solid fraction's doubles its ripple with each halving.
// Roma's kernel itself gives twice the smoothed one's ripple, and relaxing the faces inside the
// body toward its motion (as the solid fraction does) brings the step dependence back, so the
// inside is left to follow the markers (incompressibility makes it translate with them). The
// load counts that inside fluid as moving rigidly, from the outline's exact area integrals:
//   F = -rho sum(f V) + rho (A a + alpha_z z x S - omega^2 S),  M = -rho sum(r x f V) + rho (S x a + alpha_z J)
// with A the area, S the first moment and J the polar moment of the outline about the body origin.
#include <algorithm>
#include <cmath>

#include "flow_state.hpp"

namespace overtake::cfd {

double Body::signed_distance(const Eigen::Vector2d& q, double cutoff) const {
  const double fx = (q.x() - raster_x0) / raster_h, fy = (q.y() - raster_y0) / raster_h;
  if (fx < 0.0 || fy < 0.0 || fx >= raster_nx - 1 || fy >= raster_ny - 1) {
    // Beyond the raster, hence outside the outline's bounding box (by the raster's margin): the
    // distance to that box is a lower bound of the distance to the outline.
    const Eigen::Vector2d lo = outline.lower(), hi = outline.upper();
    const double bx = std::max({lo.x() - q.x(), 0.0, q.x() - hi.x()}), by = std::max({lo.y() - q.y(), 0.0, q.y() - hi.y()});
    const double bound = std::sqrt(bx * bx + by * by);
    return bound >= cutoff ? bound : outline.signed_distance(q);
  }
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const double tx = fx - i, ty = fy - j;
  const auto at = [&](int a, int b) { return raster[static_cast<std::size_t>(b * raster_nx + a)]; };
  return (1 - tx) * (1 - ty) * at(i, j) + tx * (1 - ty) * at(i + 1, j) + (1 - tx) * ty * at(i, j + 1) + tx * ty * at(i + 1, j + 1);
}

Eigen::Vector2d Body::distance_gradient(const Eigen::Vector2d& q) const {
  const double h = raster_h;
  return Eigen::Vector2d((signed_distance(q + Eigen::Vector2d(h, 0)) - signed_distance(q - Eigen::Vector2d(h, 0))) / (2 * h),
                         (signed_distance(q + Eigen::Vector2d(0, h)) - signed_distance(q - Eigen::Vector2d(0, h))) / (2 * h));
}

namespace {

/// Roma, Peskin & Berger's (1999, J. Comput. Phys. 153: 509) three-cell regularized delta,
///   phi(r) = (1 + sqrt(1 - 3 r^2)) / 3 for |r| <= 1/2, (5 - 3|r| - sqrt(1 - 3 (1 - |r|)^2)) / 6 to 3/2,
/// integrated from 0 to x (odd in x; 1/2 beyond 3/2).
double roma_integral(double x) {
  const double a = std::fabs(x), sign = x < 0 ? -1.0 : 1.0;
  const double k = 1.0 / (2.0 * std::sqrt(3.0));
  // G(w) = integral of sqrt(1 - 3 w^2) dw from 0 to w.
  auto G = [k](double w) { return 0.5 * w * std::sqrt(std::max(0.0, 1.0 - 3.0 * w * w)) + k * std::asin(std::clamp(std::sqrt(3.0) * w, -1.0, 1.0)); };
  if (a <= 0.5) return sign * (a + G(a)) / 3.0;
  if (a >= 1.5) return 0.5 * sign;
  const double half = (0.5 + G(0.5)) / 3.0;
  return sign * (half + (5.0 * (a - 0.5) - 1.5 * (a * a - 0.25) - (G(a - 1.0) - G(-0.5))) / 6.0);
}

/// Yang, Zhang, Li & Balaras (2009), J. Comput. Phys. 228: 7821: Roma's kernel averaged over one
/// cell, phi_s(r) = integral of phi over [r - 1/2, r + 1/2], four cells wide with a continuous
/// slope: a moving body's grid-crossing ripple is half of what Roma's kernel gives (docs/cfd.md).
double smoothed_roma_kernel(double r) {
  if (std::fabs(r) >= 2.0) return 0.0;
  return roma_integral(r + 0.5) - roma_integral(r - 0.5);
}

bool same_pose(const BodyState& a, const BodyState& b) {
  return a.position == b.position && a.yaw == b.yaw && a.velocity == b.velocity && a.yaw_rate == b.yaw_rate &&
         a.acceleration == b.acceleration && a.yaw_acceleration == b.yaw_acceleration && a.heave == b.heave && a.roll == b.roll &&
         a.pitch == b.pitch && a.heave_rate == b.heave_rate && a.heave_acceleration == b.heave_acceleration &&
         a.angular_velocity_xy == b.angular_velocity_xy && a.angular_acceleration_xy == b.angular_acceleration_xy;
}

}  // namespace

void lay_out_markers(Body& b, double spacing, double retraction_cells) {
  const std::vector<Eigen::Vector2d>& p = b.outline.vertices();
  const std::size_t n = p.size();
  double perimeter = 0.0;
  for (std::size_t k = 0; k < n; ++k) perimeter += (p[(k + 1) % n] - p[k]).norm();
  const auto count = static_cast<std::size_t>(std::max(8.0, std::round(perimeter / spacing)));
  const double ds = perimeter / static_cast<double>(count);
  b.marker_points.clear();
  b.marker_volume = ds * spacing;
  b.inside_area = b.outline.area();
  b.inside_centroid = b.outline.centroid();
  b.inside_polar_moment = b.outline.polar_moment();
  // Walk the counter-clockwise outline; marker m sits at arc length (m + 1/2) ds, moved inward
  // along its segment's normal.
  std::size_t seg = 0;
  double seg_start = 0.0;
  for (std::size_t m = 0; m < count; ++m) {
    const double s = (static_cast<double>(m) + 0.5) * ds;
    while (seg + 1 < n && seg_start + (p[(seg + 1) % n] - p[seg]).norm() < s) {
      seg_start += (p[(seg + 1) % n] - p[seg]).norm();
      ++seg;
    }
    const Eigen::Vector2d a = p[seg], e = p[(seg + 1) % n] - p[seg];
    const double len = e.norm();
    const Eigen::Vector2d outward = len > 0 ? Eigen::Vector2d(Eigen::Vector2d(e.y(), -e.x()) / len) : Eigen::Vector2d::Zero();
    const double t = len > 0 ? std::clamp((s - seg_start) / len, 0.0, 1.0) : 0.0;
    b.marker_points.push_back(a + t * e - retraction_cells * spacing * outward);
  }
}

void FlowSolver::State::place_markers(Body& b, const BodyState& s) {
  b.markers.clear();
  b.u_taps.clear();
  b.v_taps.clear();
  const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
  // Taps of one lattice: faces at (xf(i), yf(j)) with kernel widths hx(i), hy(j); weights
  // normalized to sum 1 (exact on a uniform grid, where they already do).
  auto taps = [&](std::vector<MarkerTap>& out, const PaddedField& field, const Eigen::Vector2d& X, double volume, bool u_lattice) {
    const auto begin = out.size();
    const int ic = static_cast<int>(grid.x.locate(X.x())), jc = static_cast<int>(grid.y.locate(X.y()));
    double sum = 0.0;
    for (int j = jc - 3; j <= jc + 3; ++j)
      for (int i = ic - 3; i <= ic + 4; ++i) {
        if (u_lattice ? (j < 0 || j >= ny || i < 0 || i > nx || !u_unknown(i)) : (i < 0 || i >= nx || j < 0 || j > ny || !v_unknown(j)))
          continue;
        const double xf = u_lattice ? ax.face(i) : ax.centre(i), yf = u_lattice ? ay.centre(j) : ay.face(j);
        const double hx = u_lattice ? ax.centre(i) - ax.centre(i - 1) : ax.size(i);
        const double hy = u_lattice ? ay.size(j) : ay.centre(j) - ay.centre(j - 1);
        const double weight = smoothed_roma_kernel((xf - X.x()) / hx) * smoothed_roma_kernel((yf - X.y()) / hy);
        if (weight <= 0.0) continue;
        out.push_back(MarkerTap{field.index(i, j), weight, volume / (hx * hy)});
        sum += weight;
      }
    for (auto k = begin; k < out.size(); ++k) {
      out[k].weight /= sum;
      out[k].spread *= out[k].weight;
    }
    return static_cast<std::uint32_t>(out.size());
  };
  for (std::size_t m = 0; m < b.marker_points.size(); ++m) {
    const Eigen::Vector2d& q = b.marker_points[m];
    PlacedMarker pm;
    pm.r = Eigen::Vector2d(c * q.x() - sn * q.y(), sn * q.x() + c * q.y());
    pm.velocity = s.velocity + s.yaw_rate * Eigen::Vector2d(-pm.r.y(), pm.r.x());
    const Eigen::Vector2d X = s.position + pm.r;
    pm.u_begin = static_cast<std::uint32_t>(b.u_taps.size());
    pm.u_end = taps(b.u_taps, u, X, b.marker_volume, true);
    pm.v_begin = static_cast<std::uint32_t>(b.v_taps.size());
    pm.v_end = taps(b.v_taps, v, X, b.marker_volume, false);
    b.markers.push_back(pm);
  }
}

void FlowSolver::State::marker_forcing(Body& b, double bdt, Eigen::Vector2d& force, double& moment) {
  const double rho = options.density;
  std::vector<Eigen::Vector2d>& slip = marker_slip;
  slip.resize(b.markers.size());
  for (int pass = 0; pass < options.marker_passes; ++pass) {
    // Interpolate every marker first, then spread (the passes are Jacobi sweeps).
    for (std::size_t m = 0; m < b.markers.size(); ++m) {
      const PlacedMarker& pm = b.markers[m];
      double U = 0.0, V = 0.0;
      for (std::uint32_t k = pm.u_begin; k < pm.u_end; ++k) U += b.u_taps[k].weight * us.a[b.u_taps[k].index];
      for (std::uint32_t k = pm.v_begin; k < pm.v_end; ++k) V += b.v_taps[k].weight * vs.a[b.v_taps[k].index];
      slip[m] = pm.velocity - Eigen::Vector2d(U, V);
    }
    for (std::size_t m = 0; m < b.markers.size(); ++m) {
      const PlacedMarker& pm = b.markers[m];
      for (std::uint32_t k = pm.u_begin; k < pm.u_end; ++k) us.a[b.u_taps[k].index] += b.u_taps[k].spread * slip[m].x();
      for (std::uint32_t k = pm.v_begin; k < pm.v_end; ++k) vs.a[b.v_taps[k].index] += b.v_taps[k].spread * slip[m].y();
      // The force on the fluid is rho slip V_l / bdt; the body feels its opposite.
      const Eigen::Vector2d f = -rho * slip[m] * b.marker_volume / bdt;
      force += f;
      moment += pm.r.x() * f.y() - pm.r.y() * f.x();
    }
  }
}

void FlowSolver::State::move_bodies() {
  for (Body& b : bodies) {
    if (b.placed && same_pose(b.state, b.placed_state)) continue;  // a fixed body is placed once
    if (b.surface_body) {
      place_surface_faces(b);  // immersed_surface.cpp
      b.placed = true;
      b.placed_state = b.state;
      continue;
    }
    b.u_faces.clear();
    b.v_faces.clear();
    const BodyState& s = b.state;
    if (options.interface_kernel == InterfaceKernel::markers) {
      place_markers(b, s);
      b.placed = true;
      b.placed_state = b.state;
      continue;
    }
    const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
    const double reach = b.outline.radius();
    const double margin = (1.0 + options.interface_width) * std::max(ax.size(0), ay.size(0));
    const auto i_lo = static_cast<int>(grid.x.locate(s.position.x() - reach - margin));
    const auto i_hi = static_cast<int>(grid.x.locate(s.position.x() + reach + margin));
    const auto j_lo = static_cast<int>(grid.y.locate(s.position.y() - reach - margin));
    const auto j_hi = static_cast<int>(grid.y.locate(s.position.y() + reach + margin));
    auto add = [&](std::vector<ForcedFace>& list, const PaddedField& field, int i, int j, const Eigen::Vector2d& x, double dx_cv,
                   double dy_cv, int component) {
      const Eigen::Vector2d r = x - s.position;
      const Eigen::Vector2d local(c * r.x() + sn * r.y(), -sn * r.x() + c * r.y());
      const double volume = dx_cv * dy_cv, delta = std::sqrt(volume);
      double alpha = 0.0;
      if (options.interface_kernel == InterfaceKernel::area) {
        const double band = 0.5 * std::hypot(dx_cv, dy_cv);  // alpha is 0 or 1 beyond |d| = band
        const double d = b.signed_distance(local, band);
        if (d >= band) return;
        if (d <= -band) {
          alpha = 1.0;
        } else {
          const Eigen::Vector2d g = b.distance_gradient(local);
          const double gn = g.norm();
          const double n_x = gn > 0 ? (c * g.x() - sn * g.y()) / gn : 1.0, n_y = gn > 0 ? (sn * g.x() + c * g.y()) / gn : 0.0;
          alpha = wall_area_fraction(d, std::fabs(n_x) * dx_cv, std::fabs(n_y) * dy_cv);
        }
      } else {
        // alpha = 0 from d = w delta / 2 on: beyond that the exact distance does not matter.
        const double d = b.signed_distance(local, 0.5 * options.interface_width * delta);
        alpha = solid_fraction(d, delta, options.interface_kernel, options.interface_width);
      }
      if (alpha <= 0.0) return;
      const Eigen::Vector2d vel = s.velocity + s.yaw_rate * Eigen::Vector2d(-r.y(), r.x());
      const Eigen::Vector2d acc = s.acceleration + s.yaw_acceleration * Eigen::Vector2d(-r.y(), r.x()) - s.yaw_rate * s.yaw_rate * r;
      list.push_back(ForcedFace{field.index(i, j), alpha, vel[component], volume, r, acc[component], 0.0});
    };
    // The slab's faces only (across ranks each forces its own).
    for (int j = j_lo; j <= j_hi; ++j)
      for (int i = std::max({i_lo, 1, fb}); i <= std::min({i_hi + 1, nx - 1, fe - 1}); ++i) {
        const double dxu = ax.centre(i) - ax.centre(i - 1), dy = ay.size(j);
        add(b.u_faces, u, i, j, Eigen::Vector2d(ax.face(i), ay.centre(j)), dxu, dy, 0);
      }
    for (int j = std::max(j_lo, 1); j <= std::min(j_hi + 1, ny - 1); ++j)
      for (int i = std::max(i_lo, cb); i <= std::min(i_hi, ce - 1); ++i) {
        const double dyv = ay.centre(j) - ay.centre(j - 1), dx = ax.size(i);
        add(b.v_faces, v, i, j, Eigen::Vector2d(ax.centre(i), ay.face(j)), dx, dyv, 1);
      }
    b.placed = true;
    b.placed_state = b.state;
  }
}

namespace {

// Across ranks: every rank's forced faces' shares of a body's load, merged into the order in which
// one process adds them (each lattice's faces by their global k, j, i), so that every rank adds
// them in that order and holds the one-process load to the bit. Per face: the key, the share and
// the two lever arms the load takes it with.
struct LoadShares {
  std::vector<double> u, v, w;  // (key, share, r1, r2) per face
  void add(std::vector<double>& list, double key, double share, double r1, double r2) { list.insert(list.end(), {key, share, r1, r2}); }
};

std::vector<double> merged(Communicator& comm, const std::vector<double>& mine) {
  std::vector<double> all = comm.gather(mine);
  const std::size_t faces = all.size() / 4;
  std::vector<std::size_t> order(faces);
  for (std::size_t f = 0; f < faces; ++f) order[f] = f;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return all[4 * a] < all[4 * b]; });
  std::vector<double> sorted(all.size());
  for (std::size_t f = 0; f < faces; ++f) std::copy_n(all.begin() + static_cast<std::ptrdiff_t>(4 * order[f]), 4, sorted.begin() + static_cast<std::ptrdiff_t>(4 * f));
  return sorted;
}

}  // namespace

void FlowSolver::State::direct_forcing(double beta, bool record_loads) {
  const double rho = options.density;
  const double bdt = beta * options.dt;
  const bool across = comm != nullptr && record_loads;
  // A face's key: its global (k, j, i) in lexicographic order, on the lattice of `field`.
  const auto key = [&](const PaddedField& field, std::size_t index) {
    const auto [i, j, k] = field.position(index);
    return (static_cast<double>(k) * (ny + 1) + j) * (nx + 1) + i;
  };
  for (Body& b : bodies) {
    Eigen::Vector2d force = Eigen::Vector2d::Zero();
    double moment = 0.0;
    // 3D bodies also: the vertical force and the moments about x and y, (r x F)_x = r_y F_z -
    // r_z F_y and (r x F)_y = r_z F_x - r_x F_z.
    double force_z = 0.0;
    Eigen::Vector2d moment_xy = Eigen::Vector2d::Zero();
    // Relaxes the face toward the body's velocity and returns the face's share of the load on the
    // body along that face's normal.
    auto relax = [&](PaddedField& field, const ForcedFace& f) {
      double& u_f = field.a[f.index];
      const double forcing = f.alpha * (f.body_velocity - u_f) / bdt;
      u_f += f.alpha * (f.body_velocity - u_f);
      return -rho * forcing * f.volume + rho * f.alpha * f.volume * f.acceleration;
    };
    // Each face's share, added in the faces' order (across ranks, after the merge below).
    const auto add_u = [&](double fx, double ry, double rz) {
      force.x() += fx;
      moment -= ry * fx;  // r x (Fx, 0) = -r_y Fx
      moment_xy.y() += rz * fx;
    };
    const auto add_v = [&](double fy, double rx, double rz) {
      force.y() += fy;
      moment += rx * fy;  // r x (0, Fy) = r_x Fy
      moment_xy.x() -= rz * fy;
    };
    const auto add_w = [&](double fz, double rx, double ry) {
      force_z += fz;
      moment_xy += Eigen::Vector2d(ry * fz, -rx * fz);
    };
    LoadShares shares;
    for (const ForcedFace& f : b.u_faces) {
      const double fx = relax(us, f);
      if (across) shares.add(shares.u, key(us, f.index), fx, f.r.y(), f.rz);
      else add_u(fx, f.r.y(), f.rz);
    }
    for (const ForcedFace& f : b.v_faces) {
      const double fy = relax(vs, f);
      if (across) shares.add(shares.v, key(vs, f.index), fy, f.r.x(), f.rz);
      else add_v(fy, f.r.x(), f.rz);
    }
    for (const ForcedFace& f : b.w_faces) {
      const double fz = relax(ws, f);
      if (across) shares.add(shares.w, key(ws, f.index), fz, f.r.x(), f.r.y());
      else add_w(fz, f.r.x(), f.r.y());
    }
    if (across) {
      const std::vector<double> u_all = merged(*comm, shares.u), v_all = merged(*comm, shares.v), w_all = merged(*comm, shares.w);
      for (std::size_t q = 0; q < u_all.size(); q += 4) add_u(u_all[q + 1], u_all[q + 2], u_all[q + 3]);
      for (std::size_t q = 0; q < v_all.size(); q += 4) add_v(v_all[q + 1], v_all[q + 2], v_all[q + 3]);
      for (std::size_t q = 0; q < w_all.size(); q += 4) add_w(w_all[q + 1], w_all[q + 2], w_all[q + 3]);
    }
    if (options.interface_kernel == InterfaceKernel::markers) {
      marker_forcing(b, bdt, force, moment);
      // The fluid inside the outline, moving with the body: rho times the integral of a_b.
      const BodyState& s = b.state;
      const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
      const Eigen::Vector2d& q = b.inside_centroid;
      const Eigen::Vector2d first = b.inside_area * Eigen::Vector2d(c * q.x() - sn * q.y(), sn * q.x() + c * q.y());
      force += rho * (b.inside_area * s.acceleration + s.yaw_acceleration * Eigen::Vector2d(-first.y(), first.x()) -
                      s.yaw_rate * s.yaw_rate * first);
      moment += rho * (first.x() * s.acceleration.y() - first.y() * s.acceleration.x() + s.yaw_acceleration * b.inside_polar_moment);
    }
    if (record_loads) {
      b.loads.force = force;
      b.loads.moment = moment;
      b.loads.force_z = force_z;
      b.loads.moment_xy = moment_xy;
    }
  }
}

}  // namespace overtake::cfd
