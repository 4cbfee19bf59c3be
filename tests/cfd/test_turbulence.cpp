// RNG k-epsilon: closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "overtake/cfd/flow_solver.hpp"

using namespace overtake::cfd;

namespace {
FlowSolver homogeneous(double dt) {
  FlowOptions o;
  o.density = 1.0;
  o.viscosity = 1e-5;
  o.dt = dt;
  o.turbulence = Turbulence::rng_k_epsilon;
  o.boundaries = std::array<BoundaryKind, 4>{BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic};
  FlowSolver s(make_grid_2d(Axis::uniform(0, 1, 8), Axis::uniform(0, 1, 8)), o);
  s.initialize_uniform(Eigen::Vector2d::Zero());
  s.set_turbulence(1.0, 1.0);
  return s;
}
double k_after(double dt, double t_end) {
  FlowSolver s = homogeneous(dt);
  const long n = std::lround(t_end / dt);
  for (long i = 0; i < n; ++i) s.step();
  std::vector<double> k, e, nt;
  s.turbulence_fields(k, e, nt);
  return k[20];
}
}  // namespace

TEST(Turbulence, DecayOfHomogeneousTurbulenceFollowsTheClosedForm) {
  // No strain: eta = 0 so C2* = C2 = 1.68, and dk/dt = -eps, deps/dt = -C2 eps^2/k give
  // k = k0 (1 + t/tau)^(-n), n = 1/(C2 - 1), tau = n k0 / eps0.
  const double n = 1.0 / (1.68 - 1.0), tau = n * 1.0 / 1.0, t_end = 2.0 * tau;
  const double exact = std::pow(1.0 + t_end / tau, -n);
  const double coarse = k_after(tau / 100, t_end), fine = k_after(tau / 200, t_end);
  std::printf("decay: exact %.6f, dt=tau/100 %.6f, dt=tau/200 %.6f\n", exact, coarse, fine);
  EXPECT_NEAR(fine, exact, 0.01 * exact);
  // Backward Euler: the error halves with the time step (first order, observed order 0.8-1.2).
  const double order = std::log2(std::fabs(coarse - exact) / std::fabs(fine - exact));
  EXPECT_GT(order, 0.8);
  EXPECT_LT(order, 1.2);
}

TEST(Turbulence, InflowValuesFromIntensityAndLengthScale) {
  FlowOptions o;
  o.density = 1.0;
  o.viscosity = 1e-5;
  o.dt = 0.01;
  o.freestream = Eigen::Vector2d(10.0, 0.0);
  o.turbulence = Turbulence::rng_k_epsilon;
  o.inflow_turbulence_intensity = 0.05;
  o.inflow_length_scale = 0.2;
  FlowSolver s(make_grid_2d(Axis::uniform(0, 4, 16), Axis::uniform(0, 2, 8)), o);
  s.initialize_uniform(o.freestream);
  for (int i = 0; i < 5; ++i) s.step();
  std::vector<double> k, e, nt;
  s.turbulence_fields(k, e, nt);
  const double k_in = 1.5 * std::pow(0.05 * 10.0, 2);  // 0.375 m^2/s^2
  const double e_in = std::pow(0.0845, 0.75) * std::pow(k_in, 1.5) / 0.2;
  // A uniform stream carries the inflow values unchanged except for their slow decay.
  EXPECT_NEAR(k[0], k_in, 0.05 * k_in);
  EXPECT_NEAR(e[0], e_in, 0.1 * e_in);
  EXPECT_NEAR(nt[0], 0.0845 * k[0] * k[0] / e[0], 1e-12);
}

// The closure alone (overtake/cfd/rng_k_epsilon.hpp) against its formulas evaluated by hand.
TEST(RngKEpsilon, CellSourcesFollowTheRngClosure) {
  const RngKEpsilonCoefficients c;
  // k = 2, eps = 4, S = 3: nu_t = C_mu k^2/eps = 0.0845; P = nu_t S^2 = 0.7605 < 10 eps;
  // eta = S k/eps = 1.5; C2* = 1.68 + 0.0845 1.5^3 (1 - 1.5/4.38) / (1 + 0.012 1.5^3).
  const RngCellSources s = rng_cell_sources(c, 2.0, 4.0, 9.0);
  EXPECT_NEAR(s.production, 0.7605, 1e-12);
  EXPECT_NEAR(s.eta, 1.5, 1e-14);
  EXPECT_NEAR(s.c2_star, 1.68 + 0.0845 * 3.375 * (1.0 - 1.5 / 4.38) / (1.0 + 0.012 * 3.375), 1e-14);
  // Above eta_0 the RNG term turns negative: C2* < C2, the strain reduces the destruction of eps.
  EXPECT_LT(rng_cell_sources(c, 2.0, 0.5, 9.0).c2_star, c.C_2eps);
  // The production limiter: P = 10 eps when nu_t S^2 exceeds it.
  EXPECT_DOUBLE_EQ(rng_cell_sources(c, 2.0, 0.01, 1e4).production, 10.0 * 0.01);
  // Equilibrium eddy viscosity and the realizability bound T <= 2 / (3 sqrt(6) C_mu S).
  EXPECT_DOUBLE_EQ(equilibrium_nu_t(c, 2.0, 4.0), 0.0845);
  EXPECT_DOUBLE_EQ(realizable_nu_t(c, 2.0, 4.0, 0.1), 0.0845 * 2.0 * 0.5);                    // k/eps bounds
  EXPECT_NEAR(realizable_nu_t(c, 2.0, 4.0, 100.0), 2.0 * 2.0 / (3.0 * std::sqrt(6.0) * 100.0), 1e-15);  // strain bounds
}

TEST(RngKEpsilon, ScalableWallFunctionGivesTheLogLawStress) {
  const RngKEpsilonCoefficients c;
  const double k = 0.5, d = 0.01, nu = 1.5e-5, Ut = 10.0;
  const WallFunction w = scalable_wall_function(c, k, d, nu, Ut);
  const double uk = std::pow(0.0845, 0.25) * std::sqrt(k);
  EXPECT_NEAR(w.u_k, uk, 1e-15);
  EXPECT_NEAR(w.y_star, uk * d / nu, 1e-9);
  // tau_w/rho = kappa u_k U_t / ln(E y*): the log law U_t / u_tau = ln(E y+) / kappa with u_tau = u_k.
  EXPECT_NEAR(w.wall_stress, 0.4187 * uk * Ut / std::log(9.793 * uk * d / nu), 1e-12);
  EXPECT_NEAR(w.production, w.wall_stress * uk / (0.4187 * d), 1e-9);
  EXPECT_NEAR(w.viscosity, w.wall_stress * d / Ut, 1e-15);
  EXPECT_NEAR(wall_epsilon(c, k, d), std::pow(0.0845, 0.75) * std::pow(k, 1.5) / (0.4187 * d), 1e-12);
  // Scalable: y* never below 11.06, so a cell deep in the viscous sublayer sees the log law's edge.
  EXPECT_DOUBLE_EQ(scalable_wall_function(c, k, 1e-7, nu, Ut).y_star, 11.06);
  // No tangential velocity, no wall viscosity.
  EXPECT_EQ(scalable_wall_function(c, k, d, nu, 0.0).viscosity, 0.0);
  // Inflow epsilon from a length scale.
  EXPECT_NEAR(length_scale_epsilon(c, 0.06, 0.5), std::pow(0.0845, 0.75) * std::pow(0.06, 1.5) / 0.5, 1e-15);
  EXPECT_NE(c.describe().find("C_mu 0.0845"), std::string::npos) << c.describe();
}
