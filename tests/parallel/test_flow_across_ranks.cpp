// The flow solver across ranks, each a slab of x (FlowOptions::communicator), against the same
// flow on one process: after every step each rank's face velocities, pressure (and k, epsilon,
// nu_t) and every body's loads equal the one-process values to the bit, in 2D and 3D, laminar and
// with RNG k-epsilon, with a moving body that crosses the cut between the ranks (ctest runs this
// binary on 1 and on 2 ranks).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "overtake/cfd/flow_solver.hpp"
#include "overtake/mpi/communicator.hpp"

using namespace overtake;

namespace {

cfd::Grid grid(bool three_d) {
  const cfd::Axis x = cfd::Axis::stretched({-6.0, 10.0, -1.5, 2.5, 0.25, 1.2, 1.5});
  const cfd::Axis y = cfd::Axis::stretched({-4.0, 4.0, -1.0, 1.0, 0.25, 1.2, 1.5});
  if (!three_d) return cfd::make_grid_2d(x, y);
  return cfd::make_grid_3d(cfd::Axis::stretched({-5.0, 8.0, -1.0, 2.0, 0.3, 1.25, 1.5}), cfd::Axis::stretched({-3.0, 3.0, -0.8, 0.8, 0.3, 1.25, 1.5}),
                           cfd::Axis::stretched({0.0, 3.0, 0.0, 1.2, 0.3, 1.25, 1.0}));
}

cfd::FlowOptions options(bool three_d, bool turbulent = false) {
  cfd::FlowOptions o;
  o.viscosity = 0.01;
  if (turbulent) {  // RNG k-epsilon with its wall functions (the body's and, in 3D, the road's)
    o.turbulence = cfd::Turbulence::rng_k_epsilon;
    o.viscosity = 1e-4;
    o.inflow_turbulence_intensity = 0.05;
    o.inflow_length_scale = 0.3;
  }
  o.dt = 0.02;
  o.freestream = Eigen::Vector2d(1.0, 0.3);  // inflow at x-min and y-min, outflow at x-max and y-max
  o.interface_kernel = cfd::InterfaceKernel::smooth;
  o.interface_width = 2.0;
  if (three_d) {
    o.z_boundaries = {cfd::BoundaryKind::wall, cfd::BoundaryKind::slip};
    o.wall_velocity = o.freestream;  // the road under a grid that moves with the body
  }
  return o;
}

// A body moving against the stream and sideways, so that it crosses the ranks' cut.
cfd::BodyState pose(double t, bool three_d) {
  cfd::BodyState s;
  s.position = Eigen::Vector2d(0.8 - 0.6 * t, 0.1 + 0.2 * t);
  s.velocity = Eigen::Vector2d(-0.6, 0.2);
  s.yaw = 0.3 * t;
  s.yaw_rate = 0.3;
  if (three_d) s.heave = 0.1;
  return s;
}

struct FlowRun {
  std::unique_ptr<cfd::FlowSolver> solver;
  FlowRun(bool three_d, bool turbulent, std::shared_ptr<cfd::Communicator> comm) {
    cfd::FlowOptions o = options(three_d, turbulent);
    o.communicator = std::move(comm);
    solver = std::make_unique<cfd::FlowSolver>(grid(three_d), o);
    if (three_d) solver->add_body(cfd::Surface::sphere(1.0, 2, Eigen::Vector3d(0.0, 0.0, 0.6)), pose(0.0, true));
    else solver->add_body(cfd::Outline::circle(1.0, 64), pose(0.0, false));
    solver->initialize_uniform(o.freestream);
  }
  cfd::StepReport step(bool three_d) {
    solver->set_body_state(0, pose(solver->time() + solver->options().dt, three_d));
    return solver->step();
  }
};

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

void compare_across_ranks(bool three_d, bool turbulent, int steps) {
  auto comm = std::make_shared<mpi::MpiCommunicator>(MPI_COMM_WORLD);
  FlowRun one(three_d, turbulent, nullptr), part(three_d, turbulent, comm);
  const cfd::Grid& g = one.solver->grid();
  const int nx = static_cast<int>(g.nx()), ny = static_cast<int>(g.ny()), nz = static_cast<int>(g.nz());
  const cfd::Slab slab = part.solver->x_slab();
  ASSERT_EQ(slab, cfd::split_cells(nx, comm->size(), comm->rank(), 4));
  const int nxl = slab.cells();
  const bool last = slab.end == nx;
  for (int n = 1; n <= steps; ++n) {
    const cfd::StepReport r1 = one.step(three_d), r2 = part.step(three_d);
    EXPECT_TRUE(same(r1.max_courant, r2.max_courant) && same(r1.max_divergence, r2.max_divergence)) << "step " << n;
    const cfd::BodyLoads &l1 = one.solver->loads(0), &l2 = part.solver->loads(0);
    EXPECT_TRUE(same(l1.force.x(), l2.force.x()) && same(l1.force.y(), l2.force.y()) && same(l1.moment, l2.moment) && same(l1.force_z, l2.force_z) &&
                same(l1.moment_xy.x(), l2.moment_xy.x()) && same(l1.moment_xy.y(), l2.moment_xy.y()))
        << "step " << n << ", rank " << comm->rank() << ": drag " << l1.force.x() << " against " << l2.force.x();
  }
  long differ = 0, compared = 0;
  auto check = [&](double a, double b) {
    ++compared;
    if (!same(a, b)) ++differ;
  };
  const std::vector<double>&u1 = one.solver->face_u(), &u2 = part.solver->face_u();
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = slab.begin; i < slab.end + (last ? 1 : 0); ++i)
        check(u1[static_cast<std::size_t>((k * ny + j) * (nx + 1) + i)], u2[static_cast<std::size_t>((k * ny + j) * (nxl + 1) + i - slab.begin)]);
  const std::vector<double>&v1 = one.solver->face_v(), &v2 = part.solver->face_v();
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = slab.begin; i < slab.end; ++i)
        check(v1[static_cast<std::size_t>((k * (ny + 1) + j) * nx + i)], v2[static_cast<std::size_t>((k * (ny + 1) + j) * nxl + i - slab.begin)]);
  if (three_d) {
    const std::vector<double>&w1 = one.solver->face_w(), &w2 = part.solver->face_w();
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = slab.begin; i < slab.end; ++i)
          check(w1[static_cast<std::size_t>((k * ny + j) * nx + i)], w2[static_cast<std::size_t>((k * ny + j) * nxl + i - slab.begin)]);
  }
  std::vector<double> a1, b1, p1, s1, a2, b2, p2, s2;
  one.solver->cell_fields(a1, b1, p1, s1);
  part.solver->cell_fields(a2, b2, p2, s2);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = slab.begin; i < slab.end; ++i) {
        check(p1[static_cast<std::size_t>((k * ny + j) * nx + i)], p2[static_cast<std::size_t>((k * ny + j) * nxl + i - slab.begin)]);
        check(s1[static_cast<std::size_t>((k * ny + j) * nx + i)], s2[static_cast<std::size_t>((k * ny + j) * nxl + i - slab.begin)]);
      }
  if (turbulent) {
    std::vector<double> k1, e1, n1, k2, e2, n2;
    one.solver->turbulence_fields(k1, e1, n1);
    part.solver->turbulence_fields(k2, e2, n2);
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = slab.begin; i < slab.end; ++i) {
          const auto a = static_cast<std::size_t>((k * ny + j) * nx + i), b = static_cast<std::size_t>((k * ny + j) * nxl + i - slab.begin);
          check(k1[a], k2[b]);
          check(e1[a], e2[b]);
          check(n1[a], n2[b]);
        }
  }
  EXPECT_EQ(differ, 0) << "rank " << comm->rank() << " of " << comm->size() << ": " << differ << " of " << compared
                       << " values differ from the one-process run's";
  EXPECT_GT(compared, 0);
  // The flow did something: the body felt a load.
  EXPECT_GT(std::abs(one.solver->loads(0).force.x()), 1e-3);
}

}  // namespace

TEST(FlowAcrossRanks, EveryRankHoldsItsSlabOfTheOneProcessFlowBitForBit2D) { compare_across_ranks(false, false, 25); }

TEST(FlowAcrossRanks, EveryRankHoldsItsSlabOfTheOneProcessFlowBitForBit3D) { compare_across_ranks(true, false, 6); }

TEST(FlowAcrossRanks, KEpsilonAcrossRanksIsTheOneProcessFlowBitForBit2D) { compare_across_ranks(false, true, 25); }

TEST(FlowAcrossRanks, KEpsilonAcrossRanksIsTheOneProcessFlowBitForBit3D) { compare_across_ranks(true, true, 6); }

// Across ranks a checkpoint is the one-process checkpoint, array for array and bit for bit; one
// written on either restores on the other, and the runs go on as the uninterrupted one.
TEST(FlowAcrossRanks, ACheckpointIsTheOneProcessCheckpointAndRestoresOnAnyRankCount) {
  auto comm = std::make_shared<mpi::MpiCommunicator>(MPI_COMM_WORLD);
  for (bool three_d : {false, true}) {
    FlowRun one(three_d, true, nullptr), part(three_d, true, comm);
    for (int n = 0; n < 4; ++n) {
      one.step(three_d);
      part.step(three_d);
    }
    const cfd::FlowCheckpoint c1 = one.solver->checkpoint(), c2 = part.solver->checkpoint();
    ASSERT_EQ(c1.arrays.size(), c2.arrays.size());
    long differ = 0;
    for (std::size_t a = 0; a < c1.arrays.size(); ++a) {
      const auto &[n1, v1] = c1.arrays[a];
      const auto &[n2, v2] = c2.arrays[a];
      ASSERT_EQ(n1, n2);
      ASSERT_EQ(v1.size(), v2.size()) << n1;
      for (std::size_t q = 0; q < v1.size(); ++q)
        if (!same(v1[q], v2[q])) ++differ;
      EXPECT_EQ(differ, 0) << "rank " << comm->rank() << ", " << (three_d ? "3D" : "2D") << ": array " << n1;
    }
    EXPECT_TRUE(c1.time == c2.time && c1.steps == c2.steps);
    // Written on the ranks, resumed on one process; written on one process, resumed on the ranks.
    FlowRun one_again(three_d, true, nullptr), part_again(three_d, true, comm);
    one_again.solver->restore(c2);
    part_again.solver->restore(c1);
    for (int n = 0; n < 3; ++n) {
      one.step(three_d);
      one_again.step(three_d);
      part_again.step(three_d);
    }
    const cfd::FlowCheckpoint a = one.solver->checkpoint(), b = one_again.solver->checkpoint(), c = part_again.solver->checkpoint();
    for (std::size_t q = 0; q < a.arrays.size(); ++q) {
      ASSERT_EQ(a.arrays[q].second.size(), b.arrays[q].second.size());
      ASSERT_EQ(a.arrays[q].second.size(), c.arrays[q].second.size());
      long off = 0;
      for (std::size_t v = 0; v < a.arrays[q].second.size(); ++v)
        if (!same(a.arrays[q].second[v], b.arrays[q].second[v]) || !same(a.arrays[q].second[v], c.arrays[q].second[v])) ++off;
      EXPECT_EQ(off, 0) << (three_d ? "3D" : "2D") << ": after the restores, array " << a.arrays[q].first;
    }
  }
}

// Points anywhere in the grid (and beyond it: clamped), sampled together across the ranks: the
// one-process velocity_at and pressure_at to the bit.
TEST(FlowAcrossRanks, SamplingAtPointsGivesTheOneProcessValues) {
  auto comm = std::make_shared<mpi::MpiCommunicator>(MPI_COMM_WORLD);
  for (bool three_d : {false, true}) {
    FlowRun one(three_d, true, nullptr), part(three_d, true, comm);
    for (int n = 0; n < 3; ++n) {
      one.step(three_d);
      part.step(three_d);
    }
    const cfd::Grid& g = one.solver->grid();
    long differ = 0, count = 0;
    auto check = [&](double a, double b) {
      ++count;
      if (!same(a, b)) ++differ;
    };
    const int n = 400;
    auto coordinate = [](const cfd::Axis& a, int q, int m) { return a.min() - 0.5 + (a.max() - a.min() + 1.0) * ((q * 37 + m * 11) % 101) / 100.0; };
    if (three_d) {
      std::vector<Eigen::Vector3d> points;
      for (int q = 0; q < n; ++q) points.emplace_back(coordinate(g.x, q, 0), coordinate(g.y, q, 1), coordinate(g.z, q, 2));
      std::vector<Eigen::Vector3d> velocity;
      std::vector<double> pressure;
      part.solver->sample(points, velocity, pressure);
      for (int q = 0; q < n; ++q) {
        const Eigen::Vector3d v = one.solver->velocity_at(points[static_cast<std::size_t>(q)]);
        for (int c = 0; c < 3; ++c) check(v[c], velocity[static_cast<std::size_t>(q)][c]);
        check(one.solver->pressure_at(points[static_cast<std::size_t>(q)]), pressure[static_cast<std::size_t>(q)]);
      }
    } else {
      std::vector<Eigen::Vector2d> points;
      for (int q = 0; q < n; ++q) points.emplace_back(coordinate(g.x, q, 0), coordinate(g.y, q, 1));
      std::vector<Eigen::Vector2d> velocity;
      std::vector<double> pressure;
      part.solver->sample(points, velocity, pressure);
      for (int q = 0; q < n; ++q) {
        const Eigen::Vector2d v = one.solver->velocity_at(points[static_cast<std::size_t>(q)]);
        check(v.x(), velocity[static_cast<std::size_t>(q)].x());
        check(v.y(), velocity[static_cast<std::size_t>(q)].y());
        check(one.solver->pressure_at(points[static_cast<std::size_t>(q)]), pressure[static_cast<std::size_t>(q)]);
      }
    }
    EXPECT_EQ(differ, 0) << (three_d ? "3D" : "2D") << ", rank " << comm->rank() << ": " << differ << " of " << count << " sampled values differ";
  }
}

TEST(FlowAcrossRanks, WhatDoesNotRunAcrossRanksYetIsRefusedByName) {
  auto comm = std::make_shared<mpi::MpiCommunicator>(MPI_COMM_WORLD);
  if (comm->size() == 1) GTEST_SKIP() << "one rank: nothing is across ranks";
  auto refused = [&](cfd::FlowOptions o, const cfd::Grid& g, const std::string& words) {
    o.communicator = comm;
    try {
      cfd::FlowSolver s(g, o);
      ADD_FAILURE() << "expected a refusal naming '" << words << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  cfd::FlowOptions o = options(false);
  cfd::FlowOptions markers = o;
  markers.interface_kernel = cfd::InterfaceKernel::markers;
  refused(markers, grid(false), "markers");
  cfd::FlowOptions periodic = o;
  periodic.boundaries = std::array<cfd::BoundaryKind, 4>{cfd::BoundaryKind::periodic, cfd::BoundaryKind::periodic, cfd::BoundaryKind::inflow,
                                                         cfd::BoundaryKind::outflow};
  refused(periodic, grid(false), "periodic");
  cfd::FlowOptions cholmod = o;
  cholmod.pressure_solver = cfd::PressureSolver::cholmod;
  refused(cholmod, grid(false), "cholmod");
  // Too few cells of x for the ranks: each needs four.
  refused(o, cfd::make_grid_2d(cfd::Axis::uniform(0.0, 1.0, 4 * comm->size() - 1), cfd::Axis::uniform(0.0, 1.0, 8)), "ranks");
  // One process's samplers say so.
  cfd::FlowOptions fine = o;
  fine.communicator = comm;
  cfd::FlowSolver s(grid(false), fine);
  EXPECT_THROW(s.velocity_at(Eigen::Vector2d(0.0, 0.0)), std::exception);
}
