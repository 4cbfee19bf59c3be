// Checkpoint and restore of the flow solver: a solver rebuilt from scratch and given the
// checkpoint continues bit for bit as the original (moving and fixed bodies, k-epsilon, a
// time-step change that restarts BDF2), with the solid-fraction and the marker forcing.
#include <gtest/gtest.h>

#include "overtake/cfd/flow_solver.hpp"

using namespace overtake::cfd;

namespace {

FlowSolver make_solver(int cells_x = 40, InterfaceKernel kernel = InterfaceKernel::linear) {
  FlowOptions o;
  o.interface_kernel = kernel;
  o.density = 1.2;
  o.viscosity = 1e-3;
  o.dt = 0.02;
  o.freestream = Eigen::Vector2d(1.0, 0.3);
  o.turbulence = Turbulence::rng_k_epsilon;
  o.threads = 1;
  FlowSolver s(make_grid_2d(Axis::uniform(-4, 8, cells_x), Axis::uniform(-4, 4, 28)), o);
  s.add_body(Outline::circle(0.6, 96), BodyState{});  // fixed: its forced faces are computed once
  BodyState b;
  b.position = Eigen::Vector2d(3.0, 0.5);
  b.velocity = Eigen::Vector2d(-0.4, 0.1);
  s.add_body(Outline::circle(0.5, 96), b);
  s.initialize_uniform(o.freestream);
  return s;
}

// Steps [from, to): the moving body's pose follows from the step index, the time step changes at 12.
void advance(FlowSolver& s, int from, int to, std::vector<double>& history) {
  for (int k = from; k < to; ++k) {
    BodyState b = s.body_state(1);
    b.position = Eigen::Vector2d(3.0, 0.5) + (k + 1) * 0.02 * b.velocity;
    s.set_body_state(1, b);
    if (k == 12) s.set_time_step(0.01);
    s.step();
    for (std::size_t i = 0; i < 2; ++i) history.insert(history.end(), {s.loads(i).force.x(), s.loads(i).force.y(), s.loads(i).moment});
  }
  const std::vector<double>& u = s.face_u();
  history.insert(history.end(), u.begin(), u.end());
  std::vector<double> k, e, nt;
  s.turbulence_fields(k, e, nt);
  history.insert(history.end(), nt.begin(), nt.end());
  history.push_back(s.time());
}

}  // namespace

TEST(FlowCheckpoint, RestoredSolverContinuesBitForBit) {
  for (const InterfaceKernel kernel : {InterfaceKernel::linear, InterfaceKernel::markers}) {
    std::vector<double> straight;
    FlowSolver a = make_solver(40, kernel);
    advance(a, 0, 24, straight);

    for (const int stop : {1, 12, 13}) {  // after the first step, just before and just after the time-step change
      std::vector<double> first, resumed;
      FlowSolver b = make_solver(40, kernel);
      advance(b, 0, stop, first);
      const FlowCheckpoint c = b.checkpoint();
      FlowSolver fresh = make_solver(40, kernel);
      fresh.restore(c);
      EXPECT_EQ(fresh.steps(), stop);
      advance(fresh, stop, 24, resumed);
      ASSERT_EQ(resumed.size(), straight.size() - 6 * static_cast<std::size_t>(stop));
      // Loads from the stop on, then the final fields: every value identical.
      for (std::size_t k = 0; k < resumed.size(); ++k)
        ASSERT_EQ(resumed[k], straight[k + 6 * static_cast<std::size_t>(stop)])
            << "kernel " << static_cast<int>(kernel) << ", stop " << stop << ", entry " << k;
    }
  }
}

TEST(FlowCheckpoint, AnotherGridIsRefused) {
  FlowSolver a = make_solver();
  std::vector<double> h;
  advance(a, 0, 2, h);
  FlowSolver other = make_solver(44);
  try {
    other.restore(a.checkpoint());
    FAIL() << "a checkpoint of another grid was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("grid"), std::string::npos) << e.what();
  }
}
