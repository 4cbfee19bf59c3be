// Phase 1 for 3D bodies: a closed triangulated surface (STL) immersed in a 3D grid.
//
// The direct forcing and the loads are those of the plan view (immersed_boundary.cpp), on three
// lattices instead of two: every u, v and w face near the surface gets the solid fraction
//   alpha = clamp(1/2 - d / Delta, 0, 1),   Delta = (dx dy dz)^(1/3) of the face's control volume,
// with d the signed distance to the surface (negative inside), and its velocity is relaxed toward
// the body's rigid-body velocity V + omega z x r there. The load adds the moments about the grid's
// x and y axes and the vertical force: M = -rho sum(r x f V) + rho sum(alpha V r x a_b).
// The signed distance is a body-fixed raster at half the finest cell, computed once per body:
//   - unsigned: the distance to the nearest triangle (closest point on a triangle, Ericson 2005,
//     Real-Time Collision Detection, 5.1.5), computed only within a band about the surface
//     (each triangle visits the raster points of its box grown by the band) and clamped beyond it;
//   - sign: a point is inside when a vertical ray from it crosses the surface an odd number of
//     times (each raster column's crossings are found once, with the column nudged off the
//     triangle edges and vertices by a tiny irrational offset).
// The sedan's surface (15 000 triangles) rasterizes in about a second on 2 cores.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "flow_state.hpp"

namespace overtake::cfd {

namespace {

/// The point of triangle (a, b, c) closest to p (Ericson 2005, 5.1.5: by Voronoi regions).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

Eigen::Matrix3d body_rotation(const BodyState& s) {
  const double cy = std::cos(s.yaw), sy = std::sin(s.yaw), cp = std::cos(s.pitch), sp = std::sin(s.pitch);
  const double cr = std::cos(s.roll), sr = std::sin(s.roll);
  Eigen::Matrix3d rz, ry, rx;
  rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
  rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
  return rz * ry * rx;
}

void set_euler_rates(BodyState& s, const Eigen::Vector3d& rates, const Eigen::Vector3d& accelerations) {
  // omega = yaw' e_z + pitch' e_y' + roll' e_x'', with e_y' = Rz e_y and e_x'' = Rz Ry e_x; its
  // derivative adds the turning of e_y' (by yaw' e_z) and of e_x'' (by yaw' e_z + pitch' e_y').
  const double cy = std::cos(s.yaw), sy = std::sin(s.yaw), cp = std::cos(s.pitch), sp = std::sin(s.pitch);
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ(), ey(-sy, cy, 0.0), ex(cy * cp, sy * cp, -sp);
  const Eigen::Vector3d turn_y = rates.z() * ez, turn_x = rates.z() * ez + rates.y() * ey;
  const Eigen::Vector3d omega = rates.z() * ez + rates.y() * ey + rates.x() * ex;
  const Eigen::Vector3d alpha = accelerations.z() * ez + accelerations.y() * ey + rates.y() * turn_y.cross(ey) + accelerations.x() * ex +
                                rates.x() * turn_x.cross(ex);
  s.angular_velocity_xy = omega.head<2>();
  s.yaw_rate = omega.z();
  s.angular_acceleration_xy = alpha.head<2>();
  s.yaw_acceleration = alpha.z();
}

RigidMotion::RigidMotion(const BodyState& s)
    : rotation(body_rotation(s)),
      origin(s.position.x(), s.position.y(), s.heave),
      velocity(s.velocity.x(), s.velocity.y(), s.heave_rate),
      acceleration(s.acceleration.x(), s.acceleration.y(), s.heave_acceleration),
      omega(s.angular_velocity_xy.x(), s.angular_velocity_xy.y(), s.yaw_rate),
      alpha(s.angular_acceleration_xy.x(), s.angular_acceleration_xy.y(), s.yaw_acceleration),
      tilted(s.roll != 0.0 || s.pitch != 0.0) {}

void build_surface_raster(Body& b, const Surface& surface, double h, double band) {
  const auto& tris = surface.triangle_list();
  const double margin = band + 2.0 * h;
  b.box_lower = surface.lower();
  b.box_upper = surface.upper();
  b.raster_h = h;
  b.raster_x0 = b.box_lower.x() - margin;
  b.raster_y0 = b.box_lower.y() - margin;
  b.raster_z0 = b.box_lower.z() - margin;
  const Eigen::Vector3d extent = b.box_upper - b.box_lower;
  b.raster_nx = static_cast<int>(std::ceil((extent.x() + 2 * margin) / h)) + 2;
  b.raster_ny = static_cast<int>(std::ceil((extent.y() + 2 * margin) / h)) + 2;
  b.raster_nz = static_cast<int>(std::ceil((extent.z() + 2 * margin) / h)) + 2;
  const int nx = b.raster_nx, ny = b.raster_ny, nz = b.raster_nz;
  const auto plane = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  b.raster.assign(plane * static_cast<std::size_t>(nz), band);
  b.horizontal_radius = 0.0;
  b.radius = 0.0;
  for (const auto& t : tris)
    for (const auto& p : t) {
      b.horizontal_radius = std::max(b.horizontal_radius, std::hypot(p.x(), p.y()));
      b.radius = std::max(b.radius, p.norm());
    }
  auto lo_index = [&](double x, double x0) { return std::max(0, static_cast<int>(std::floor((x - x0) / h))); };
  // Unsigned distance within the band: plane by plane, so each thread writes its own planes.
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < nz; ++k) {
    const double z = b.raster_z0 + k * h;
    for (const auto& t : tris) {
      const double tz_lo = std::min({t[0].z(), t[1].z(), t[2].z()}), tz_hi = std::max({t[0].z(), t[1].z(), t[2].z()});
      if (z < tz_lo - band || z > tz_hi + band) continue;
      const double x_lo = std::min({t[0].x(), t[1].x(), t[2].x()}) - band, x_hi = std::max({t[0].x(), t[1].x(), t[2].x()}) + band;
      const double y_lo = std::min({t[0].y(), t[1].y(), t[2].y()}) - band, y_hi = std::max({t[0].y(), t[1].y(), t[2].y()}) + band;
      const int i0 = lo_index(x_lo, b.raster_x0), i1 = std::min(nx - 1, static_cast<int>(std::ceil((x_hi - b.raster_x0) / h)));
      const int j0 = lo_index(y_lo, b.raster_y0), j1 = std::min(ny - 1, static_cast<int>(std::ceil((y_hi - b.raster_y0) / h)));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const Eigen::Vector3d p(b.raster_x0 + i * h, b.raster_y0 + j * h, z);
          const double d = (p - closest_on_triangle(p, t[0], t[1], t[2])).norm();
          double& r = b.raster[static_cast<std::size_t>(k) * plane + static_cast<std::size_t>(j * nx + i)];
          r = std::min(r, d);
        }
    }
  }
  // Sign: the crossings of each raster column (x_i, y_j) with the surface, nudged off the mesh's
  // edges and vertices.
  const double ex = 1.0e-7 * h * std::sqrt(2.0), ey = 1.0e-7 * h * std::sqrt(3.0);
  std::vector<std::vector<double>> crossings(plane);
  for (const auto& t : tris) {
    const double x_lo = std::min({t[0].x(), t[1].x(), t[2].x()}), x_hi = std::max({t[0].x(), t[1].x(), t[2].x()});
    const double y_lo = std::min({t[0].y(), t[1].y(), t[2].y()}), y_hi = std::max({t[0].y(), t[1].y(), t[2].y()});
    const int i0 = lo_index(x_lo - ex, b.raster_x0), i1 = std::min(nx - 1, static_cast<int>(std::ceil((x_hi - b.raster_x0) / h)));
    const int j0 = lo_index(y_lo - ey, b.raster_y0), j1 = std::min(ny - 1, static_cast<int>(std::ceil((y_hi - b.raster_y0) / h)));
    const Eigen::Vector2d a(t[0].x(), t[0].y()), e1(t[1].x() - t[0].x(), t[1].y() - t[0].y()), e2(t[2].x() - t[0].x(), t[2].y() - t[0].y());
    const double det = e1.x() * e2.y() - e1.y() * e2.x();
    if (det == 0.0) continue;  // vertical triangle: a nudged column never meets it
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const Eigen::Vector2d q(b.raster_x0 + i * h + ex - a.x(), b.raster_y0 + j * h + ey - a.y());
        const double s = (q.x() * e2.y() - q.y() * e2.x()) / det, u = (e1.x() * q.y() - e1.y() * q.x()) / det;
        if (s < 0.0 || u < 0.0 || s + u > 1.0) continue;
        crossings[static_cast<std::size_t>(j * nx + i)].push_back(t[0].z() + s * (t[1].z() - t[0].z()) + u * (t[2].z() - t[0].z()));
      }
  }
  for (std::size_t col = 0; col < plane; ++col) {
    std::vector<double>& zs = crossings[col];
    if (zs.size() % 2 != 0) {
      const double x = b.raster_x0 + static_cast<double>(col % static_cast<std::size_t>(nx)) * h;
      const double y = b.raster_y0 + static_cast<double>(col / static_cast<std::size_t>(nx)) * h;
      throw std::invalid_argument("the body surface is not closed: the vertical line at x = " + std::to_string(x) + ", y = " +
                                  std::to_string(y) + " m crosses it " + std::to_string(zs.size()) + " times");
    }
    std::sort(zs.begin(), zs.end());
    std::size_t below = 0;
    for (int k = 0; k < nz; ++k) {
      const double z = b.raster_z0 + k * h;
      while (below < zs.size() && zs[below] < z) ++below;
      if (below % 2 == 1) b.raster[static_cast<std::size_t>(k) * plane + col] *= -1.0;
    }
  }
  b.surface_body = true;
}

double Body::signed_distance_3d(const Eigen::Vector3d& q, double cutoff) const {
  const double fx = (q.x() - raster_x0) / raster_h, fy = (q.y() - raster_y0) / raster_h, fz = (q.z() - raster_z0) / raster_h;
  if (fx < 0.0 || fy < 0.0 || fz < 0.0 || fx >= raster_nx - 1 || fy >= raster_ny - 1 || fz >= raster_nz - 1) {
    // Beyond the raster, hence outside the surface's box by more than the band: any value at
    // least the cutoff will do, and the distance to the box is a lower bound of the true one.
    const Eigen::Vector3d gap = (box_lower - q).cwiseMax(q - box_upper).cwiseMax(0.0);
    return std::max(gap.norm(), cutoff);
  }
  const int i = static_cast<int>(fx), j = static_cast<int>(fy), k = static_cast<int>(fz);
  const double tx = fx - i, ty = fy - j, tz = fz - k;
  const auto plane = static_cast<std::size_t>(raster_nx) * static_cast<std::size_t>(raster_ny);
  const double* r = raster.data() + static_cast<std::size_t>(k) * plane + static_cast<std::size_t>(j * raster_nx + i);
  const auto nxs = static_cast<std::size_t>(raster_nx);
  const double c00 = (1 - tx) * r[0] + tx * r[1], c10 = (1 - tx) * r[nxs] + tx * r[nxs + 1];
  const double c01 = (1 - tx) * r[plane] + tx * r[plane + 1], c11 = (1 - tx) * r[plane + nxs] + tx * r[plane + nxs + 1];
  return (1 - tz) * ((1 - ty) * c00 + ty * c10) + tz * ((1 - ty) * c01 + ty * c11);
}

Eigen::Vector3d Body::distance_gradient_3d(const Eigen::Vector3d& q) const {
  const double h = raster_h;
  Eigen::Vector3d g;
  for (int c = 0; c < 3; ++c) {
    const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(c);
    g[c] = (signed_distance_3d(q + e) - signed_distance_3d(q - e)) / (2 * h);
  }
  return g;
}

void FlowSolver::State::place_surface_faces(Body& b) {
  b.u_faces.clear();
  b.v_faces.clear();
  b.w_faces.clear();
  const RigidMotion m(b.state);
  // The index box of the surface's reach, grown by enough cells for the band.
  const int grow = static_cast<int>(std::ceil(0.5 * options.interface_width)) + 2;
  const BodyReach reach = b.reach(m);
  const int i_lo = std::max(0, static_cast<int>(grid.x.locate(m.origin.x() - reach.horizontal)) - grow);
  const int i_hi = std::min(nx - 1, static_cast<int>(grid.x.locate(m.origin.x() + reach.horizontal)) + grow);
  const int j_lo = std::max(0, static_cast<int>(grid.y.locate(m.origin.y() - reach.horizontal)) - grow);
  const int j_hi = std::min(ny - 1, static_cast<int>(grid.y.locate(m.origin.y() + reach.horizontal)) + grow);
  const int k_lo = std::max(0, static_cast<int>(grid.z.locate(reach.z_low)) - grow);
  const int k_hi = std::min(nz - 1, static_cast<int>(grid.z.locate(reach.z_high)) + grow);
  auto add = [&](std::vector<ForcedFace>& list, const PaddedField& field, int i, int j, int k, const Eigen::Vector3d& x, double volume,
                 int component) {
    const Eigen::Vector3d r = x - m.origin;
    const double delta = std::cbrt(volume);
    const double d = b.signed_distance_3d(m.to_body(r), 0.5 * options.interface_width * delta);
    const double alpha = solid_fraction(d, delta, options.interface_kernel, options.interface_width);
    if (alpha <= 0.0) return;
    list.push_back(ForcedFace{field.index(i, j, k), alpha, m.velocity_at(r)[component], volume, Eigen::Vector2d(r.x(), r.y()),
                              m.acceleration_at(r)[component], r.z()});
  };
  for (int k = k_lo; k <= k_hi; ++k)
    for (int j = j_lo; j <= j_hi; ++j)
      for (int i = std::max({i_lo, 1, fb}); i <= std::min({i_hi + 1, nx - 1, fe - 1}); ++i)  // the slab's faces only
        add(b.u_faces, u, i, j, k, {ax.face(i), ay.centre(j), az.centre(k)}, (ax.centre(i) - ax.centre(i - 1)) * ay.size(j) * az.size(k), 0);
  for (int k = k_lo; k <= k_hi; ++k)
    for (int j = std::max(j_lo, 1); j <= std::min(j_hi + 1, ny - 1); ++j)
      for (int i = std::max(i_lo, cb); i <= std::min(i_hi, ce - 1); ++i)
        add(b.v_faces, v, i, j, k, {ax.centre(i), ay.face(j), az.centre(k)}, ax.size(i) * (ay.centre(j) - ay.centre(j - 1)) * az.size(k), 1);
  for (int k = std::max(k_lo, 1); k <= std::min(k_hi + 1, nz - 1); ++k)
    for (int j = j_lo; j <= j_hi; ++j)
      for (int i = std::max(i_lo, cb); i <= std::min(i_hi, ce - 1); ++i)
        add(b.w_faces, w, i, j, k, {ax.centre(i), ay.centre(j), az.face(k)}, ax.size(i) * ay.size(j) * (az.centre(k) - az.centre(k - 1)), 2);
}

}  // namespace overtake::cfd
