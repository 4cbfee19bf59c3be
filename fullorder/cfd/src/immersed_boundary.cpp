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

double solid_fraction(double d, double delta, InterfaceKernel kernel, double width) {
  const double s = std::clamp(0.5 - d / (width * delta), 0.0, 1.0);
  return kernel == InterfaceKernel::smooth ? s * s * (3.0 - 2.0 * s) : s;
}

bool same_pose(const BodyState& a, const BodyState& b) {
  return a.position == b.position && a.yaw == b.yaw && a.velocity == b.velocity && a.yaw_rate == b.yaw_rate &&
         a.acceleration == b.acceleration && a.yaw_acceleration == b.yaw_acceleration;
}

}  // namespace

void FlowSolver::State::move_bodies() {
  for (Body& b : bodies) {
    if (b.placed && same_pose(b.state, b.placed_state)) continue;  // a fixed body is placed once
    b.u_faces.clear();
    b.v_faces.clear();
    const BodyState& s = b.state;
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
      list.push_back(ForcedFace{field.index(i, j), alpha, vel[component], volume, r, acc[component]});
    };
    for (int j = j_lo; j <= j_hi; ++j)
      for (int i = std::max(i_lo, 1); i <= std::min(i_hi + 1, nx - 1); ++i) {
        const double dxu = ax.centre(i) - ax.centre(i - 1), dy = ay.size(j);
        add(b.u_faces, u, i, j, Eigen::Vector2d(ax.face(i), ay.centre(j)), dxu, dy, 0);
      }
    for (int j = std::max(j_lo, 1); j <= std::min(j_hi + 1, ny - 1); ++j)
      for (int i = i_lo; i <= i_hi; ++i) {
        const double dyv = ay.centre(j) - ay.centre(j - 1), dx = ax.size(i);
        add(b.v_faces, v, i, j, Eigen::Vector2d(ax.centre(i), ay.face(j)), dx, dyv, 1);
      }
    b.placed = true;
    b.placed_state = b.state;
  }
}

void FlowSolver::State::direct_forcing(double beta, bool record_loads) {
  const double rho = options.density;
  const double bdt = beta * options.dt;
  for (Body& b : bodies) {
    Eigen::Vector2d force = Eigen::Vector2d::Zero();
    double moment = 0.0;
    for (const ForcedFace& f : b.u_faces) {
      double& us_f = us.a[f.index];
      const double forcing = f.alpha * (f.body_velocity - us_f) / bdt;
      us_f += f.alpha * (f.body_velocity - us_f);
      force.x() += -rho * forcing * f.volume + rho * f.alpha * f.volume * f.acceleration;
      moment += f.r.y() * (rho * forcing * f.volume - rho * f.alpha * f.volume * f.acceleration);  // r x (Fx, 0) = -r_y Fx
    }
    for (const ForcedFace& f : b.v_faces) {
      double& vs_f = vs.a[f.index];
      const double forcing = f.alpha * (f.body_velocity - vs_f) / bdt;
      vs_f += f.alpha * (f.body_velocity - vs_f);
      force.y() += -rho * forcing * f.volume + rho * f.alpha * f.volume * f.acceleration;
      moment += f.r.x() * (-rho * forcing * f.volume + rho * f.alpha * f.volume * f.acceleration);  // r x (0, Fy) = r_x Fy
    }
    if (record_loads) {
      b.loads.force = force;
      b.loads.moment = moment;
    }
  }
}

}  // namespace overtake::cfd
