// Order of accuracy on the Taylor-Green vortex in a periodic box (closed form, decaying):
//   u = -cos x sin y F(t),  v = sin x cos y F(t),  F = exp(-2 nu t)
// Space: errors on 16^2, 32^2, 64^2 with a time step small enough for the time error not to
// matter. Time: errors of dt, dt/2, dt/4 against a run with dt/16 on the same grid, which removes
// the spatial error. Both observed orders must be >= 1.8.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "overtake/cfd/flow_solver.hpp"

using namespace overtake::cfd;

namespace {

constexpr double kPi = std::numbers::pi;

FlowSolver make_solver(int n, double dt, double nu, ConvectionScheme scheme, double relaxation = 0.0) {
  Grid g = make_grid_2d(Axis::uniform(0.0, 2 * kPi, static_cast<std::size_t>(n)), Axis::uniform(0.0, 2 * kPi, static_cast<std::size_t>(n)));
  FlowOptions o;
  o.density = 1.0;
  o.viscosity = nu;
  o.dt = dt;
  o.convection = scheme;
  o.plan_view_relaxation = relaxation;
  o.boundaries = std::array<BoundaryKind, 4>{BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic};
  FlowSolver s(std::move(g), o);
  s.initialize([](const Eigen::Vector2d& x) { return Eigen::Vector2d(-std::cos(x.x()) * std::sin(x.y()), std::sin(x.x()) * std::cos(x.y())); });
  return s;
}

void run_to(FlowSolver& s, double t_end) {
  const long n = std::lround(t_end / s.options().dt);
  for (long k = 0; k < n; ++k) s.step();
}

// RMS error of the face velocities against the exact solution at time t (with a relaxation
// toward the freestream, here at rest, at rate lambda: F = exp(-(2 nu + lambda) t)).
double rms_error(const FlowSolver& s, double t, double nu, double lambda = 0.0) {
  const Grid& g = s.grid();
  const double F = std::exp(-(2.0 * nu + lambda) * t);
  const auto& u = s.face_u();
  const auto& v = s.face_v();
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t j = 0; j < g.ny(); ++j)
    for (std::size_t i = 0; i < g.nx(); ++i) {
      const double eu = u[j * (g.nx() + 1) + i] + std::cos(g.x.face(i)) * std::sin(g.y.centre(j)) * F;
      const double ev = v[j * g.nx() + i] - std::sin(g.x.centre(i)) * std::cos(g.y.face(j)) * F;
      sum += eu * eu + ev * ev;
      count += 2;
    }
  return std::sqrt(sum / static_cast<double>(count));
}

double rms_difference(const FlowSolver& a, const FlowSolver& b) {
  double sum = 0.0;
  const auto &ua = a.face_u(), &ub = b.face_u(), &va = a.face_v(), &vb = b.face_v();
  for (std::size_t k = 0; k < ua.size(); ++k) sum += (ua[k] - ub[k]) * (ua[k] - ub[k]);
  for (std::size_t k = 0; k < va.size(); ++k) sum += (va[k] - vb[k]) * (va[k] - vb[k]);
  return std::sqrt(sum / static_cast<double>(ua.size() + va.size()));
}

}  // namespace

TEST(TaylorGreen, SecondOrderInSpace) {
  const double nu = 0.05, t_end = 0.5, dt = 2.5e-3;
  std::vector<double> errors;
  for (int n : {16, 32, 64}) {
    FlowSolver s = make_solver(n, dt, nu, ConvectionScheme::central);
    run_to(s, t_end);
    errors.push_back(rms_error(s, t_end, nu));
  }
  const double order1 = std::log2(errors[0] / errors[1]);
  const double order2 = std::log2(errors[1] / errors[2]);
  RecordProperty("space_order_16_32", std::to_string(order1));
  RecordProperty("space_order_32_64", std::to_string(order2));
  std::printf("Taylor-Green space: errors %.3e %.3e %.3e, observed orders %.3f %.3f\n", errors[0], errors[1], errors[2], order1, order2);
  EXPECT_GE(order1, 1.8);
  EXPECT_GE(order2, 1.8);
}

TEST(TaylorGreen, SecondOrderInTime) {
  const double nu = 0.01, t_end = 1.0;
  const int n = 32;
  FlowSolver reference = make_solver(n, 0.1 / 16, nu, ConvectionScheme::central);
  run_to(reference, t_end);
  std::vector<double> errors;
  for (double dt : {0.1, 0.05, 0.025}) {
    FlowSolver s = make_solver(n, dt, nu, ConvectionScheme::central);
    run_to(s, t_end);
    errors.push_back(rms_difference(s, reference));
  }
  const double order1 = std::log2(errors[0] / errors[1]);
  const double order2 = std::log2(errors[1] / errors[2]);
  std::printf("Taylor-Green time: errors %.3e %.3e %.3e, observed orders %.3f %.3f\n", errors[0], errors[1], errors[2], order1, order2);
  EXPECT_GE(order1, 1.8);
  EXPECT_GE(order2, 1.8);
}

TEST(TaylorGreen, LimitedSchemeIsBoundedAndConverges) {
  // The TVD scheme clips at extrema, so it is not held to 1.8 here; it must converge and stay
  // closer than first-order upwind.
  const double nu = 0.05, t_end = 0.5, dt = 2.5e-3;
  std::vector<double> tvd, upwind;
  for (int n : {16, 32, 64}) {
    FlowSolver a = make_solver(n, dt, nu, ConvectionScheme::limited_linear);
    run_to(a, t_end);
    tvd.push_back(rms_error(a, t_end, nu));
    FlowSolver b = make_solver(n, dt, nu, ConvectionScheme::upwind);
    run_to(b, t_end);
    upwind.push_back(rms_error(b, t_end, nu));
  }
  std::printf("Taylor-Green limited-linear: errors %.3e %.3e %.3e, orders %.3f %.3f; upwind %.3e %.3e %.3e\n", tvd[0], tvd[1], tvd[2],
              std::log2(tvd[0] / tvd[1]), std::log2(tvd[1] / tvd[2]), upwind[0], upwind[1], upwind[2]);
  EXPECT_LT(tvd[2], tvd[1]);
  EXPECT_LT(tvd[1], tvd[0]);
  EXPECT_LT(tvd[2], 0.5 * upwind[2]);
  EXPECT_GT(std::log2(tvd[1] / tvd[2]), 1.2);
}

// The plan view's relaxation toward the freestream (FlowOptions::plan_view_relaxation) is linear,
// and the Taylor-Green vortex stays an exact solution with it: the amplitude decays at 2 nu +
// lambda. The relaxed run must follow that decay as closely as the plain run follows its own (the
// two exact answers differ by 1 - exp(-lambda t) = 63 % of the amplitude here).
TEST(TaylorGreen, PlanViewRelaxationDecaysTheVortexAtItsRate) {
  const double nu = 0.05, t_end = 0.5, dt = 2.5e-3, lambda = 2.0;
  FlowSolver plain = make_solver(32, dt, nu, ConvectionScheme::central);
  FlowSolver relaxed = make_solver(32, dt, nu, ConvectionScheme::central, lambda);
  run_to(plain, t_end);
  run_to(relaxed, t_end);
  const double e_plain = rms_error(plain, t_end, nu), e_relaxed = rms_error(relaxed, t_end, nu, lambda);
  const double e_unrelaxed_answer = rms_error(relaxed, t_end, nu);  // against the answer without the relaxation
  std::printf("Taylor-Green relaxed at %.1f /s: error %.3e (plain run %.3e; against the plain answer %.3e)\n", lambda, e_relaxed, e_plain,
              e_unrelaxed_answer);
  EXPECT_LT(e_relaxed, 1.5 * e_plain);
  EXPECT_LT(e_relaxed, 0.01 * e_unrelaxed_answer);
}

TEST(TaylorGreen, PlanViewRelaxationIsRefusedWhereItDoesNotApply) {
  Grid g = make_grid_2d(Axis::uniform(0.0, 1.0, 8), Axis::uniform(0.0, 1.0, 8));
  FlowOptions o;
  o.plan_view_relaxation = -1.0;
  EXPECT_THROW(FlowSolver(g, o), std::invalid_argument);
  o.plan_view_relaxation = 5.0;
  o.interface_kernel = InterfaceKernel::markers;
  EXPECT_THROW(FlowSolver(g, o), std::invalid_argument);
  o.interface_kernel = InterfaceKernel::linear;
  EXPECT_NO_THROW(FlowSolver(g, o));
}

TEST(TaylorGreen, DivergenceFreeAfterEveryStep) {
  FlowSolver s = make_solver(32, 0.01, 0.05, ConvectionScheme::limited_linear);
  for (int k = 0; k < 20; ++k) EXPECT_LT(s.step().max_divergence, 1e-9);
}
