// The solver on 3D grids (nz > 1): the same code path as the plan view, with the z terms on.
//
// Order of accuracy on the Arnold-Beltrami-Childress flow in a periodic box, an exact solution of
// the Navier-Stokes equations: u = (A sin z + C cos y, B sin x + A cos z, C sin y + B cos x) F(t),
// F = exp(-nu t). It is a Beltrami field (curl u = u), so (u . grad) u = grad |u|^2 / 2 is taken
// up by the pressure, and every velocity component depends on two coordinates: the convection and
// diffusion of all three components along all three axes are exercised. Space: errors on 8^3,
// 16^3, 32^3 with a small time step; time: dt, dt/2, dt/4 against dt/16 on one grid. Both observed
// orders must be >= 1.8, as in 2D (test_taylor_green.cpp).
// Consistency: a plan-view flow set up on a 3D grid with w = 0 and slip or periodic top and bottom
// stays in its planes, and every plane equals the 2D solver's result to round-off.
// Bodies: a cylinder given as a 3D surface equals the plan-view cylinder; a sphere at Re = 20.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "overtake/cfd/flow_solver.hpp"
#include "overtake/cfd/surface.hpp"

using namespace overtake::cfd;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kA = 1.0, kB = 0.8, kC = 0.6;

/// A circular cylinder of diameter D as a closed surface: a prism of `sides` sides along z from
/// z0 to z1, with fan caps.
Surface prism_cylinder(double D, int sides, double z0, double z1) {
  std::vector<std::array<Eigen::Vector3d, 3>> t;
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * kPi * k / sides, b = 2 * kPi * (k + 1) / sides;
    const Eigen::Vector3d p0(0.5 * D * std::cos(a), 0.5 * D * std::sin(a), z0), p1(0.5 * D * std::cos(b), 0.5 * D * std::sin(b), z0);
    const Eigen::Vector3d q0(p0.x(), p0.y(), z1), q1(p1.x(), p1.y(), z1);
    t.push_back({p0, p1, q1});
    t.push_back({p0, q1, q0});
    t.push_back({Eigen::Vector3d(0, 0, z0), p1, p0});
    t.push_back({Eigen::Vector3d(0, 0, z1), q0, q1});
  }
  return Surface(std::move(t));
}

Eigen::Vector3d abc_flow(const Eigen::Vector3d& x) {
  return Eigen::Vector3d(kA * std::sin(x.z()) + kC * std::cos(x.y()), kB * std::sin(x.x()) + kA * std::cos(x.z()),
                         kC * std::sin(x.y()) + kB * std::cos(x.x()));
}

FlowSolver make_abc(int n, double dt, double nu) {
  const auto cells = static_cast<std::size_t>(n);
  Grid g = make_grid_3d(Axis::uniform(0.0, 2 * kPi, cells), Axis::uniform(0.0, 2 * kPi, cells), Axis::uniform(0.0, 2 * kPi, cells));
  FlowOptions o;
  o.density = 1.0;
  o.viscosity = nu;
  o.dt = dt;
  o.convection = ConvectionScheme::central;
  o.boundaries = std::array<BoundaryKind, 4>{BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic};
  o.z_boundaries = {BoundaryKind::periodic, BoundaryKind::periodic};
  FlowSolver s(std::move(g), o);
  s.initialize_3d(abc_flow);
  return s;
}

void run_to(FlowSolver& s, double t_end) {
  const long n = std::lround(t_end / s.options().dt);
  for (long k = 0; k < n; ++k) s.step();
}

// RMS error of the face velocities against the exact solution at time t.
double abc_error(const FlowSolver& s, double t, double nu) {
  const Grid& g = s.grid();
  const double F = std::exp(-nu * t);
  const std::size_t nx = g.nx(), ny = g.ny(), nz = g.nz();
  const auto &u = s.face_u(), &v = s.face_v(), &w = s.face_w();
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        const double eu = u[(k * ny + j) * (nx + 1) + i] - F * abc_flow({g.x.face(i), g.y.centre(j), g.z.centre(k)}).x();
        const double ev = v[(k * (ny + 1) + j) * nx + i] - F * abc_flow({g.x.centre(i), g.y.face(j), g.z.centre(k)}).y();
        const double ew = w[(k * ny + j) * nx + i] - F * abc_flow({g.x.centre(i), g.y.centre(j), g.z.face(k)}).z();
        sum += eu * eu + ev * ev + ew * ew;
        count += 3;
      }
  return std::sqrt(sum / static_cast<double>(count));
}

double rms_difference(const FlowSolver& a, const FlowSolver& b) {
  double sum = 0.0;
  std::size_t count = 0;
  for (auto face : {&FlowSolver::face_u, &FlowSolver::face_v, &FlowSolver::face_w}) {
    const std::vector<double>& fa = (a.*face)();
    const std::vector<double>& fb = (b.*face)();
    for (std::size_t k = 0; k < fa.size(); ++k) sum += (fa[k] - fb[k]) * (fa[k] - fb[k]);
    count += fa.size();
  }
  return std::sqrt(sum / static_cast<double>(count));
}

}  // namespace

TEST(ThreeD, BeltramiFlowIsSecondOrderInSpace) {
  const double nu = 0.05, t_end = 0.25, dt = 2.5e-3;
  std::vector<double> errors;
  for (int n : {8, 16, 32}) {
    FlowSolver s = make_abc(n, dt, nu);
    run_to(s, t_end);
    errors.push_back(abc_error(s, t_end, nu));
  }
  const double order1 = std::log2(errors[0] / errors[1]);
  const double order2 = std::log2(errors[1] / errors[2]);
  std::printf("ABC flow space: errors %.3e %.3e %.3e, observed orders %.3f %.3f\n", errors[0], errors[1], errors[2], order1, order2);
  EXPECT_GE(order1, 1.8);
  EXPECT_GE(order2, 1.8);
}

TEST(ThreeD, BeltramiFlowIsSecondOrderInTime) {
  const double nu = 0.01, t_end = 1.0;
  const int n = 16;
  FlowSolver reference = make_abc(n, 0.1 / 16, nu);
  run_to(reference, t_end);
  std::vector<double> errors;
  for (double dt : {0.1, 0.05, 0.025}) {
    FlowSolver s = make_abc(n, dt, nu);
    run_to(s, t_end);
    errors.push_back(rms_difference(s, reference));
  }
  const double order1 = std::log2(errors[0] / errors[1]);
  const double order2 = std::log2(errors[1] / errors[2]);
  std::printf("ABC flow time: errors %.3e %.3e %.3e, observed orders %.3f %.3f\n", errors[0], errors[1], errors[2], order1, order2);
  EXPECT_GE(order1, 1.8);
  EXPECT_GE(order2, 1.8);
}

TEST(ThreeD, DivergenceFreeAfterEveryStep) {
  FlowSolver s = make_abc(12, 0.02, 0.05);
  for (int k = 0; k < 10; ++k) EXPECT_LT(s.step().max_divergence, 1e-9);
}

// A vortex carried by a stream through a stretched box: inflow at x-min, outflow at x-max, slip
// sides; in 3D also slip (or periodic) top and bottom. Every plane of the 3D run must equal the
// 2D run: the z terms of a flow without z variation and without w are zero.
TEST(ThreeD, PlanarFlowOnAThreeDimensionalGridEqualsTheTwoDimensionalSolver) {
  AxisSpec xs{-4.0, 6.0, -1.5, 1.5, 0.2, 1.1, 0.6};
  AxisSpec ys{-3.0, 3.0, -1.0, 1.0, 0.2, 1.1, 0.6};
  FlowOptions o;
  o.density = 1.0;
  o.viscosity = 0.01;
  o.dt = 0.02;
  o.freestream = Eigen::Vector2d(1.0, 0.0);
  auto vortex = [](double x, double y) {
    const double r2 = x * x + y * y, g = std::exp(-r2 / 0.5);
    return Eigen::Vector2d(1.0 - 1.5 * y * g, 1.5 * x * g);
  };
  FlowSolver flat(make_grid_2d(Axis::stretched(xs), Axis::stretched(ys)), o);
  flat.initialize([&](const Eigen::Vector2d& x) { return vortex(x.x(), x.y()); });
  for (BoundaryKind top : {BoundaryKind::slip, BoundaryKind::periodic}) {
    FlowOptions o3 = o;
    o3.z_boundaries = {top, top};
    FlowSolver deep(make_grid_3d(Axis::stretched(xs), Axis::stretched(ys), Axis::uniform(0.0, 1.0, 4)), o3);
    deep.initialize_3d([&](const Eigen::Vector3d& x) {
      const Eigen::Vector2d v = vortex(x.x(), x.y());
      return Eigen::Vector3d(v.x(), v.y(), 0.0);
    });
    FlowSolver reference(make_grid_2d(Axis::stretched(xs), Axis::stretched(ys)), o);
    reference.initialize([&](const Eigen::Vector2d& x) { return vortex(x.x(), x.y()); });
    for (int step = 0; step < 40; ++step) {
      reference.step();
      deep.step();
    }
    const std::vector<double>& u2 = reference.face_u();
    const std::vector<double>& v2 = reference.face_v();
    const std::vector<double>& u3 = deep.face_u();
    const std::vector<double>& v3 = deep.face_v();
    ASSERT_EQ(u3.size(), 4 * u2.size());
    ASSERT_EQ(v3.size(), 4 * v2.size());
    double worst = 0.0, swirl = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
      for (std::size_t f = 0; f < u2.size(); ++f) worst = std::max(worst, std::fabs(u3[k * u2.size() + f] - u2[f]));
      for (std::size_t f = 0; f < v2.size(); ++f) worst = std::max(worst, std::fabs(v3[k * v2.size() + f] - v2[f]));
    }
    for (double v : v2) swirl = std::max(swirl, std::fabs(v));
    double w_max = 0.0;
    for (double w : deep.face_w()) w_max = std::max(w_max, std::fabs(w));
    std::printf("planar flow, %s top and bottom: max |3D - 2D| %.3e, max |w| %.3e (max |v| %.3f)\n",
                top == BoundaryKind::slip ? "slip" : "periodic", worst, w_max, swirl);
    EXPECT_GT(swirl, 0.1);  // the vortex is still there to compare
    EXPECT_LT(worst, 1e-11);
    EXPECT_LT(w_max, 1e-11);
  }
}

TEST(ThreeD, CheckpointContinuesBitForBit) {
  FlowSolver a = make_abc(8, 0.05, 0.05);
  for (int k = 0; k < 3; ++k) a.step();
  const FlowCheckpoint c = a.checkpoint();
  FlowSolver b = make_abc(8, 0.05, 0.05);
  b.restore(c);
  for (int k = 0; k < 3; ++k) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.face_u(), b.face_u());
  EXPECT_EQ(a.face_v(), b.face_v());
  EXPECT_EQ(a.face_w(), b.face_w());
  // A 2D checkpoint does not restore into the 3D solver.
  FlowSolver flat(make_grid_2d(Axis::uniform(0.0, 2 * kPi, 8), Axis::uniform(0.0, 2 * kPi, 8)), a.options());
  EXPECT_THROW(b.restore(flat.checkpoint()), std::invalid_argument);
}

TEST(ThreeD, WhatIsNotBuiltYetIsRefusedWithAMessage) {
  const Grid g = make_grid_3d(Axis::uniform(0.0, 1.0, 8), Axis::uniform(0.0, 1.0, 8), Axis::uniform(0.0, 1.0, 8));
  FlowOptions o;
  FlowSolver s(g, o);
  EXPECT_THROW(s.add_body(Outline::circle(0.1, 32), BodyState{}), std::invalid_argument);
  FlowOptions ground = o;
  ground.z_boundaries = {BoundaryKind::inflow, BoundaryKind::slip};
  EXPECT_THROW(FlowSolver(g, ground), std::invalid_argument);
  FlowOptions markers = o;
  markers.interface_kernel = InterfaceKernel::markers;
  EXPECT_THROW(FlowSolver(g, markers), std::invalid_argument);
  FlowSolver flat(make_grid_2d(Axis::uniform(0.0, 1.0, 8), Axis::uniform(0.0, 1.0, 8)), o);
  EXPECT_THROW(flat.add_body(Surface::sphere(0.2, 1, Eigen::Vector3d(0.5, 0.5, 0.0)), BodyState{}), std::invalid_argument);
  // An open surface (one triangle short of a sphere) is refused when it is rasterized.
  std::vector<std::array<Eigen::Vector3d, 3>> open = Surface::sphere(0.3, 1, Eigen::Vector3d(0.5, 0.5, 0.5)).triangle_list();
  // Drop the triangle nearest the top, where vertical lines cross the hole.
  const auto top = std::max_element(open.begin(), open.end(), [](const auto& a, const auto& b) {
    return a[0].z() + a[1].z() + a[2].z() < b[0].z() + b[1].z() + b[2].z();
  });
  open.erase(top);
  EXPECT_THROW(s.add_body(Surface(open), BodyState{}), std::invalid_argument);
}

// The moving ground: Stokes' first problem. A wall at z = 0 slides at U under fluid at rest; the
// exact velocity is u = U erfc(z / (2 sqrt(nu t))). Started from the exact profile at t0 (not
// impulsively, whose singular start would dominate the error), run to t1 and compared on three
// grids: the observed order must be >= 1.8.
TEST(ThreeD, MovingGroundDragsTheFluidAsStokesFirstProblem) {
  const double nu = 0.01, U = 1.0, t0 = 0.25, t1 = 1.0, H = 1.0;
  auto exact = [&](double z, double t) { return U * std::erfc(z / (2.0 * std::sqrt(nu * t))); };
  std::vector<double> errors;
  for (std::size_t n : {16, 32, 64}) {
    FlowOptions o;
    o.density = 1.0;
    o.viscosity = nu;
    o.dt = 2.5e-3;
    o.convection = ConvectionScheme::central;
    o.boundaries = std::array<BoundaryKind, 4>{BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic};
    o.z_boundaries = {BoundaryKind::wall, BoundaryKind::slip};
    o.wall_velocity = Eigen::Vector2d(U, 0.0);
    FlowSolver s(make_grid_3d(Axis::uniform(0.0, 1.0, 4), Axis::uniform(0.0, 1.0, 4), Axis::uniform(0.0, H, n)), o);
    s.initialize_3d([&](const Eigen::Vector3d& x) { return Eigen::Vector3d(exact(x.z(), t0), 0.0, 0.0); });
    run_to(s, t1 - t0);
    const Grid& g = s.grid();
    const std::vector<double>& u = s.face_u();
    double sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double e = u[(k * g.ny() + 1) * (g.nx() + 1) + 1] - exact(g.z.centre(k), t1);
      sum += e * e;
    }
    errors.push_back(std::sqrt(sum / static_cast<double>(n)));
  }
  const double order1 = std::log2(errors[0] / errors[1]);
  const double order2 = std::log2(errors[1] / errors[2]);
  std::printf("Stokes first problem: errors %.3e %.3e %.3e, observed orders %.3f %.3f\n", errors[0], errors[1], errors[2], order1, order2);
  EXPECT_LT(errors[2], 1e-3 * U);
  EXPECT_GE(order1, 1.8);
  EXPECT_GE(order2, 1.8);
}

// A sphere in a uniform stream at Re = 20 (steady, attached wake). The standard drag curves give
// C_D = 24/Re (1 + 0.15 Re^0.687) = 2.61 (Schiller & Naumann 1933) and 24/Re (1 + 0.1935
// Re^0.6305) = 2.74 (Clift, Grace & Weber 1978, table 5.2); held to 5 % of the first. Coarse test
// grid, 8 cells per diameter with the solid fraction, domain 12 D x 8 D x 8 D (1.2 % blockage);
// by symmetry the side force, lift and moments vanish. Re = 100 on three grids: docs/cfd.md.
TEST(ThreeD, SphereDragAtReynoldsTwenty) {
  const double D = 1.0, U = 1.0, nu = U * D / 20.0;
  AxisSpec xs{-4.0, 8.0, -0.75, 1.5, D / 8, 1.12, 0.75};
  AxisSpec ys{-4.0, 4.0, -0.75, 0.75, D / 8, 1.12, 0.75};
  FlowOptions o;
  o.density = 1.0;
  o.viscosity = nu;
  o.dt = 0.05;
  o.freestream = Eigen::Vector2d(U, 0.0);
  Grid g = make_grid_3d(Axis::stretched(xs), Axis::stretched(ys), Axis::stretched(ys));
  std::printf("sphere grid: %s\n", g.describe().c_str());
  FlowSolver s(std::move(g), o);
  s.add_body(Surface::sphere(D, 3), BodyState{});
  s.initialize_uniform(Eigen::Vector2d(U, 0.0));
  const double q_area = 0.5 * U * U * std::numbers::pi * D * D / 4.0;
  double cd = 0.0, cy = 0.0, cz = 0.0, cm = 0.0;
  int samples = 0;
  const int steps = 240, average_from = 200;
  for (int n = 1; n <= steps; ++n) {
    s.step();
    if (n <= average_from) continue;
    const BodyLoads& l = s.loads(0);
    cd += l.force.x() / q_area;
    cy += l.force.y() / q_area;
    cz += l.force_z / q_area;
    cm += (std::fabs(l.moment) + l.moment_xy.norm()) / (q_area * D);
    ++samples;
  }
  cd /= samples;
  cy /= samples;
  cz /= samples;
  cm /= samples;
  const double reference = 24.0 / 20.0 * (1.0 + 0.15 * std::pow(20.0, 0.687));
  std::printf("sphere Re 20: C_D %.4f (Schiller-Naumann %.4f, %+.2f %%), C_Y %.2e, C_Z %.2e, |C_M| %.2e\n", cd, reference,
              100.0 * (cd / reference - 1.0), cy, cz, cm);
  EXPECT_NEAR(cd, reference, 0.05 * reference);
  EXPECT_LT(std::fabs(cy), 0.01 * cd);
  EXPECT_LT(std::fabs(cz), 0.01 * cd);
  EXPECT_LT(cm, 0.01 * cd);
}

// A cylinder given as a surface (a 128-sided prism reaching beyond the domain in z) on a 3D grid
// of four cubic cells in z, periodic, is the plan-view cylinder: its drag per metre must equal
// the 2D solver's with the same cells to round-off, and the moment about y must be the drag times
// the slab's mid-height (the arm of every z layer's share).
TEST(ThreeD, ExtrudedCylinderEqualsThePlanView) {
  const double D = 1.0, U = 1.0, h = D / 8;
  AxisSpec xs{-6.0, 10.0, -1.0, 2.0, h, 1.1, 0.5};
  AxisSpec ys{-6.0, 6.0, -1.0, 1.0, h, 1.1, 0.5};
  FlowOptions o;
  o.density = 1.0;
  o.viscosity = U * D / 20.0;
  o.dt = 0.04;
  o.freestream = Eigen::Vector2d(U, 0.0);
  FlowSolver flat(make_grid_2d(Axis::stretched(xs), Axis::stretched(ys)), o);
  flat.add_body(Outline::circle(D, 128), BodyState{});
  flat.initialize_uniform(Eigen::Vector2d(U, 0.0));
  FlowOptions o3 = o;
  o3.z_boundaries = {BoundaryKind::periodic, BoundaryKind::periodic};
  const double depth = 4 * h;
  FlowSolver deep(make_grid_3d(Axis::stretched(xs), Axis::stretched(ys), Axis::uniform(0.0, depth, 4)), o3);
  deep.add_body(prism_cylinder(D, 128, -1.0, 1.5), BodyState{});
  deep.initialize_uniform(Eigen::Vector2d(U, 0.0));
  for (int k = 0; k < 50; ++k) {
    flat.step();
    deep.step();
  }
  const BodyLoads &l2 = flat.loads(0), &l3 = deep.loads(0);
  std::printf("extruded cylinder: drag per metre 2D %.8f, 3D %.8f; My / Fx %.6f (mid-height %.6f)\n", l2.force.x(), l3.force.x() / depth,
              l3.moment_xy.y() / l3.force.x(), 0.5 * depth);
  EXPECT_NEAR(l3.force.x() / depth, l2.force.x(), 1e-6 * l2.force.x());
  EXPECT_NEAR(l3.force.y() / depth, l2.force.y(), 1e-6 * l2.force.x());
  EXPECT_NEAR(l3.moment / depth, l2.moment, 1e-6 * l2.force.x());
  EXPECT_NEAR(l3.moment_xy.y() / l3.force.x(), 0.5 * depth, 1e-6);
  EXPECT_NEAR(l3.force_z, 0.0, 1e-9 * l3.force.x());
}

// RNG k-epsilon on a 3D grid: the plan-view vortex of the planar test, carried by a turbulent
// stream, on four periodic layers equals the 2D k-epsilon solver layer by layer; then the extruded
// cylinder at Re = 20 000 with wall functions on its 3D surface against the plan view.
TEST(ThreeD, KEpsilonOnAThreeDimensionalGridEqualsThePlanView) {
  AxisSpec xs{-4.0, 6.0, -1.5, 1.5, 0.2, 1.1, 0.6};
  AxisSpec ys{-3.0, 3.0, -1.0, 1.0, 0.2, 1.1, 0.6};
  FlowOptions o;
  o.density = 1.0;
  o.viscosity = 1e-4;
  o.dt = 0.02;
  o.freestream = Eigen::Vector2d(1.0, 0.0);
  o.turbulence = Turbulence::rng_k_epsilon;
  o.inflow_turbulence_intensity = 0.05;
  o.inflow_length_scale = 0.2;
  auto vortex = [](double x, double y) {
    const double g = std::exp(-(x * x + y * y) / 0.5);
    return Eigen::Vector2d(1.0 - 1.5 * y * g, 1.5 * x * g);
  };
  FlowSolver flat(make_grid_2d(Axis::stretched(xs), Axis::stretched(ys)), o);
  flat.initialize([&](const Eigen::Vector2d& x) { return vortex(x.x(), x.y()); });
  FlowOptions o3 = o;
  o3.z_boundaries = {BoundaryKind::periodic, BoundaryKind::periodic};
  FlowSolver deep(make_grid_3d(Axis::stretched(xs), Axis::stretched(ys), Axis::uniform(0.0, 0.8, 4)), o3);
  deep.initialize_3d([&](const Eigen::Vector3d& x) {
    const Eigen::Vector2d v = vortex(x.x(), x.y());
    return Eigen::Vector3d(v.x(), v.y(), 0.0);
  });
  for (int step = 0; step < 40; ++step) {
    flat.step();
    deep.step();
  }
  std::vector<double> k2, e2, n2, k3, e3, n3;
  flat.turbulence_fields(k2, e2, n2);
  deep.turbulence_fields(k3, e3, n3);
  ASSERT_EQ(n3.size(), 4 * n2.size());
  double worst = 0.0, nut_max = 0.0;
  for (std::size_t k = 0; k < 4; ++k)
    for (std::size_t c = 0; c < n2.size(); ++c) {
      worst = std::max(worst, std::fabs(n3[k * n2.size() + c] - n2[c]) / std::max(n2[c], 1e-12));
      nut_max = std::max(nut_max, n2[c]);
    }
  std::printf("k-epsilon planar flow: max relative |nu_t 3D - 2D| %.3e (max nu_t %.3e)\n", worst, nut_max);
  EXPECT_GT(nut_max, 10 * o.viscosity);  // the turbulence is there to compare
  EXPECT_LT(worst, 1e-9);

  // The extruded cylinder with wall functions.
  const double D = 1.0, h = D / 8;
  AxisSpec cx{-6.0, 10.0, -1.0, 2.0, h, 1.1, 0.5};
  AxisSpec cy{-6.0, 6.0, -1.0, 1.0, h, 1.1, 0.5};
  FlowOptions oc = o;
  oc.viscosity = 1.0 / 20000.0;
  oc.dt = 0.04;
  FlowSolver cyl2(make_grid_2d(Axis::stretched(cx), Axis::stretched(cy)), oc);
  cyl2.add_body(Outline::circle(D, 128), BodyState{});
  cyl2.initialize_uniform(Eigen::Vector2d(1.0, 0.0));
  FlowOptions oc3 = oc;
  oc3.z_boundaries = {BoundaryKind::periodic, BoundaryKind::periodic};
  FlowSolver cyl3(make_grid_3d(Axis::stretched(cx), Axis::stretched(cy), Axis::uniform(0.0, 4 * h, 4)), oc3);
  cyl3.add_body(prism_cylinder(D, 128, -1.0, 1.5), BodyState{});
  cyl3.initialize_uniform(Eigen::Vector2d(1.0, 0.0));
  for (int step = 0; step < 50; ++step) {
    cyl2.step();
    cyl3.step();
  }
  const double drag2 = cyl2.loads(0).force.x(), drag3 = cyl3.loads(0).force.x() / (4 * h);
  std::printf("k-epsilon extruded cylinder: drag per metre 2D %.6f, 3D %.6f (%+.2e)\n", drag2, drag3, drag3 / drag2 - 1.0);
  EXPECT_NEAR(drag3, drag2, 1e-6 * drag2);
}

// A 3D k-epsilon run with a body over the ground (wall functions on the surface and on the
// ground, whose normals the checkpoint carries) continues bit for bit from its checkpoint.
TEST(ThreeD, KEpsilonCheckpointWithABodyOverTheGroundContinuesBitForBit) {
  auto make = [] {
    FlowOptions o;
    o.density = 1.0;
    o.viscosity = 1e-4;
    o.dt = 0.02;
    o.freestream = Eigen::Vector2d(1.0, 0.0);
    o.turbulence = Turbulence::rng_k_epsilon;
    o.z_boundaries = {BoundaryKind::wall, BoundaryKind::slip};
    FlowSolver s(make_grid_3d(Axis::uniform(-2.0, 4.0, 24), Axis::uniform(-2.0, 2.0, 16), Axis::uniform(0.0, 2.0, 8)), o);
    s.add_body(Surface::sphere(1.0, 2, Eigen::Vector3d(0.0, 0.0, 0.75)), BodyState{});
    s.initialize_uniform(Eigen::Vector2d(1.0, 0.0));
    return s;
  };
  FlowSolver a = make();
  for (int k = 0; k < 3; ++k) a.step();
  FlowSolver b = make();
  b.restore(a.checkpoint());
  for (int k = 0; k < 3; ++k) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.face_u(), b.face_u());
  EXPECT_EQ(a.face_w(), b.face_w());
  std::vector<double> ka, ea, na, kb, eb, nb;
  a.turbulence_fields(ka, ea, na);
  b.turbulence_fields(kb, eb, nb);
  EXPECT_EQ(na, nb);
  EXPECT_EQ(a.loads(0).force_z, b.loads(0).force_z);
  EXPECT_GT(a.loads(0).force.x(), 0.0);
}

namespace {
/// A sphere moving through a stretched 3D box (inflow, outflow, slip sides; z slip or
/// periodic), `steps` steps with the given pressure solver and threads: loads and w faces.
std::vector<double> moving_sphere(PressureSolver solver, int threads, BoundaryKind z_sides, int steps = 6) {
  FlowOptions o;
  o.density = 1.0;
  o.viscosity = 0.02;
  o.dt = 0.04;
  o.freestream = Eigen::Vector2d(1.0, 0.1);
  o.threads = threads;
  o.pressure_solver = solver;
  o.z_boundaries = {z_sides, z_sides};
  AxisSpec xs{-3.0, 6.0, -0.8, 1.2, 0.125, 1.15, 0.75}, ys{-2.5, 2.5, -0.8, 0.8, 0.125, 1.15, 0.75};
  FlowSolver s(make_grid_3d(Axis::stretched(xs), Axis::stretched(ys), Axis::stretched({-2.0, 2.0, -0.8, 0.8, 0.125, 1.2, 0.75})), o);
  BodyState b;
  b.velocity = Eigen::Vector2d(-0.3, 0.0);
  s.add_body(Surface::sphere(1.0, 3), b);
  s.initialize_uniform(o.freestream);
  std::vector<double> out;
  for (int k = 0; k < steps; ++k) {
    b.position += b.velocity * o.dt;
    s.set_body_state(0, b);
    s.step();
    out.insert(out.end(), {s.loads(0).force.x(), s.loads(0).force.y(), s.loads(0).force_z, s.loads(0).moment});
  }
  const auto& w = s.face_w();
  out.insert(out.end(), w.begin(), w.end());
  return out;
}
}  // namespace

// The pressure solved by diagonalization (the 3D default with an outflow side) gives CHOLMOD's
// solution to round-off, with slip or periodic top and bottom, and the same bits with 1 and 2
// threads; without an outflow side it is refused (the operator would be singular).
TEST(ThreeD, DiagonalizedPressureEqualsCholmodToRoundOff) {
  for (BoundaryKind z : {BoundaryKind::slip, BoundaryKind::periodic}) {
    const std::vector<double> fdm = moving_sphere(PressureSolver::diagonalization, 1, z);
    const std::vector<double> chol = moving_sphere(PressureSolver::cholmod, 1, z);
    ASSERT_EQ(fdm.size(), chol.size());
    double scale = 0.0, diff = 0.0;
    for (std::size_t k = 0; k < fdm.size(); ++k) {
      scale = std::max(scale, std::fabs(chol[k]));
      diff = std::max(diff, std::fabs(fdm[k] - chol[k]));
    }
    std::printf("diagonalization against CHOLMOD (%s z): largest difference %.2e of %.3g\n", z == BoundaryKind::slip ? "slip" : "periodic", diff,
                scale);
    EXPECT_LT(diff, 1e-10 * scale);
    EXPECT_GT(scale, 0.0);
  }
  EXPECT_EQ(moving_sphere(PressureSolver::diagonalization, 1, BoundaryKind::slip, 3),
            moving_sphere(PressureSolver::diagonalization, 2, BoundaryKind::slip, 3));
  FlowOptions closed;
  closed.pressure_solver = PressureSolver::diagonalization;
  closed.boundaries = std::array<BoundaryKind, 4>{BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic};
  closed.z_boundaries = {BoundaryKind::periodic, BoundaryKind::periodic};
  EXPECT_THROW(FlowSolver(make_grid_3d(Axis::uniform(0.0, 1.0, 8), Axis::uniform(0.0, 1.0, 8), Axis::uniform(0.0, 1.0, 8)), closed),
               std::invalid_argument);
}
