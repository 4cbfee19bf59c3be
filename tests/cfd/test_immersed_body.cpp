// Immersed bodies: boundary typing from the freestream, free-stream preservation, and forces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "overtake/cfd/flow_solver.hpp"

using namespace overtake::cfd;

TEST(Boundaries, TypedFromTheFreestream) {
  // Headwind (-x) plus crosswind toward +y: inflow at x-max and y-min, outflow at x-min and y-max.
  FlowOptions o;
  o.freestream = Eigen::Vector2d(-25.0, 10.0);
  FlowSolver s(make_grid_2d(Axis::uniform(0, 10, 8), Axis::uniform(0, 10, 8)), o);
  const auto b = s.boundaries();
  EXPECT_EQ(b[x_min], BoundaryKind::outflow);
  EXPECT_EQ(b[x_max], BoundaryKind::inflow);
  EXPECT_EQ(b[y_min], BoundaryKind::inflow);
  EXPECT_EQ(b[y_max], BoundaryKind::outflow);
}

TEST(Boundaries, UniformStreamIsPreserved) {
  FlowOptions o;
  o.density = 1.0;
  o.viscosity = 0.01;
  o.dt = 0.01;
  o.freestream = Eigen::Vector2d(1.0, 0.3);
  AxisSpec sx{-5, 10, -1, 1, 0.1, 1.1, 0.5}, sy{-5, 5, -1, 1, 0.1, 1.1, 0.5};
  FlowSolver s(make_grid_2d(Axis::stretched(sx), Axis::stretched(sy)), o);
  s.initialize_uniform(o.freestream);
  for (int k = 0; k < 50; ++k) s.step();
  for (const Eigen::Vector2d& x : {Eigen::Vector2d(0, 0), Eigen::Vector2d(8, 4), Eigen::Vector2d(-4, -4)}) {
    EXPECT_NEAR(s.velocity_at(x).x(), 1.0, 1e-10);
    EXPECT_NEAR(s.velocity_at(x).y(), 0.3, 1e-10);
  }
}

namespace {

/// A cylinder at Re = 20 (steady, symmetric wake), coarse (D/10) in a small domain: a quick check
/// of signs and symmetry; the validation at D/16 and D/32 in a 2%-blockage domain is in docs/cfd.md.
BodyLoads steady_cylinder(InterfaceKernel kernel) {
  FlowOptions o;
  o.density = 1.0;
  o.viscosity = 0.05;
  o.dt = 0.025;
  o.freestream = Eigen::Vector2d(1.0, 0.0);
  o.interface_kernel = kernel;
  AxisSpec sx{-8, 15, -1, 2, 0.1, 1.1, 1.0}, sy{-8, 8, -1, 1, 0.1, 1.1, 1.0};
  FlowSolver s(make_grid_2d(Axis::stretched(sx), Axis::stretched(sy)), o);
  s.add_body(Outline::circle(1.0, 256), BodyState{});
  s.initialize_uniform(o.freestream);
  for (int k = 0; k < 800; ++k) s.step();
  return s.loads(0);
}

}  // namespace

TEST(ImmersedBody, StokesLikeDragPointsDownstreamAndSymmetricBodyHasNoLift) {
  for (const InterfaceKernel kernel : {InterfaceKernel::linear, InterfaceKernel::markers}) {
    const BodyLoads l = steady_cylinder(kernel);
    const double cd = l.force.x() / (0.5 * 1.0 * 1.0 * 1.0);
    std::printf("cylinder Re=20, kernel %d: Cd %.4f Cl %.2e\n", static_cast<int>(kernel), cd, l.force.y() / 0.5);
    // Reference: Cd = 2.05 - 2.15 at Re = 20 (Tritton 1959; Dennis & Chang 1970 2.05).
    EXPECT_GT(cd, 1.9);
    EXPECT_LT(cd, 2.4);
    EXPECT_NEAR(l.force.y(), 0.0, 1e-6 * std::fabs(l.force.x()));
    EXPECT_NEAR(l.moment, 0.0, 1e-6 * std::fabs(l.force.x()));
  }
}

namespace {

/// A circle moving through a stretched grid at an angle to the stream for `steps` steps: its
/// loads every step and the final u field.
std::vector<double> moving_circle(int threads, PressureSolver solver = PressureSolver::automatic,
                                  Eigen::Vector2d freestream = Eigen::Vector2d(1.0, 0.2), int steps = 40,
                                  std::optional<std::array<BoundaryKind, 4>> boundaries = std::nullopt) {
  FlowOptions o;
  o.boundaries = boundaries;
  o.density = 1.0;
  o.viscosity = 0.01;
  o.dt = 0.01;
  o.freestream = freestream;
  o.threads = threads;
  o.pressure_solver = solver;
  AxisSpec sx{-6, 12, -1, 3, 0.08, 1.1, 1.0}, sy{-6, 6, -1, 1, 0.08, 1.1, 1.0};
  FlowSolver s(make_grid_2d(Axis::stretched(sx), Axis::stretched(sy)), o);
  BodyState b;
  b.velocity = Eigen::Vector2d(-0.3, 0.0);  // a moving body: the solid fractions change every step
  s.add_body(Outline::circle(1.0, 128), b);
  s.initialize_uniform(o.freestream);
  std::vector<double> history;
  for (int k = 0; k < steps; ++k) {
    b.position += b.velocity * o.dt;
    s.set_body_state(0, b);
    s.step();
    history.push_back(s.loads(0).force.x());
    history.push_back(s.loads(0).force.y());
    history.push_back(s.loads(0).moment);
  }
  const auto& u = s.face_u();
  history.insert(history.end(), u.begin(), u.end());
  return history;
}

}  // namespace

TEST(Threads, OneAndTwoThreadsGiveBitwiseIdenticalResults) {
  const std::vector<double> one = moving_circle(1), two = moving_circle(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k) ASSERT_EQ(one[k], two[k]) << "entry " << k;
}

// The 2D default with an outflow side: the y eigen-transform and tridiagonal lines along x give
// CHOLMOD's solution to round-off, with the Dirichlet (outflow) side where the elimination along
// x starts, where it ends, or on y only; with x periodic the full diagonalization does.
TEST(Pressure, SeparableSolversEqualCholmodToRoundOff) {
  using B = BoundaryKind;
  struct Case {
    const char* what;
    Eigen::Vector2d stream;
    std::optional<std::array<B, 4>> boundaries;
  };
  const Case cases[] = {{"lines, outflow at x max and y max", {1.0, 0.2}, std::nullopt},
                        {"lines, outflow at x min and y max", {-1.0, 0.2}, std::nullopt},
                        {"lines, outflow at x max only", {1.0, 0.0}, std::nullopt},
                        {"lines, outflow at y max only", {0.0, 1.0}, std::nullopt},
                        {"full diagonalization, x periodic", {0.3, 1.0}, std::array<B, 4>{B::periodic, B::periodic, B::inflow, B::outflow}}};
  for (const Case& c : cases) {
    const std::vector<double> separable = moving_circle(1, PressureSolver::diagonalization, c.stream, 10, c.boundaries);
    const std::vector<double> cholmod = moving_circle(1, PressureSolver::cholmod, c.stream, 10, c.boundaries);
    ASSERT_EQ(separable.size(), cholmod.size());
    double scale = 0.0, diff = 0.0;
    for (std::size_t k = 0; k < cholmod.size(); ++k) {
      scale = std::max(scale, std::fabs(cholmod[k]));
      diff = std::max(diff, std::fabs(separable[k] - cholmod[k]));
    }
    std::printf("%s: largest difference from CHOLMOD %.2e of %.3g\n", c.what, diff, scale);
    EXPECT_LT(diff, 1e-10 * scale) << c.what;
    EXPECT_GT(diff, 0.0) << c.what;  // a different solver: not the same bits
  }
  // The default is the separable solver where there is an outflow side.
  EXPECT_EQ(moving_circle(1, PressureSolver::automatic, {1.0, 0.2}, 5), moving_circle(1, PressureSolver::diagonalization, {1.0, 0.2}, 5));
}

// A closed box (periodic all round) has no Dirichlet side: the automatic choice falls back to
// CHOLMOD with a pinned cell, and the diagonalization is refused.
TEST(Pressure, ClosedDomainFallsBackToCholmodAndDiagonalizationIsRefused) {
  FlowOptions o;
  o.dt = 0.01;
  o.boundaries = std::array<BoundaryKind, 4>{BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic};
  const Grid grid = make_grid_2d(Axis::uniform(0.0, 1.0, 16), Axis::uniform(0.0, 1.0, 16));
  FlowSolver automatic(grid, o);
  automatic.initialize_uniform(Eigen::Vector2d(0.5, 0.25));
  const StepReport r = automatic.step();
  EXPECT_LT(r.max_divergence, 1e-10);
  o.pressure_solver = PressureSolver::diagonalization;
  EXPECT_THROW(FlowSolver(grid, o), std::invalid_argument);
}
