// The pressure Poisson equation across ranks (fullorder/parallel) against the one-process
// solver's operator (cfd::pressure_operator), on 1 and on 2 ranks (ctest runs this binary both
// ways: tests/parallel/CMakeLists.txt).
#include <gtest/gtest.h>
#include <mpi.h>

#include <Eigen/Sparse>
#include <cmath>
#include <stdexcept>
#include <string>

#include "overtake/cfd/pressure_operator.hpp"
#include "overtake/parallel/distributed_poisson.hpp"

using namespace overtake;

namespace {

int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int size() {
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

// A small stretched grid: 2D 20 x 14 cells, 3D 14 x 10 x 8.
cfd::Grid small_grid(bool three_d) {
  const cfd::Axis x = cfd::Axis::stretched({-6.0, 10.0, -1.0, 2.0, 0.4, 1.15, 2.0});
  const cfd::Axis y = cfd::Axis::stretched({-5.0, 5.0, -1.0, 1.0, 0.4, 1.15, 2.0});
  if (!three_d) return cfd::make_grid_2d(x, y);
  return cfd::make_grid_3d(cfd::Axis::stretched({-6.0, 8.0, -1.0, 2.0, 0.6, 1.2, 2.0}), cfd::Axis::stretched({-4.0, 4.0, -1.0, 1.0, 0.6, 1.2, 2.0}),
                           cfd::Axis::stretched({0.0, 4.0, 0.0, 1.5, 0.4, 1.2, 1.0}));
}

parallel::PoissonSides to_sides(const std::array<cfd::BoundaryKind, 6>& bc) {
  parallel::PoissonSides s{};
  for (std::size_t i = 0; i < 6; ++i)
    s[i] = bc[i] == cfd::BoundaryKind::outflow    ? parallel::PoissonSide::zero_value
           : bc[i] == cfd::BoundaryKind::periodic ? parallel::PoissonSide::periodic
                                                  : parallel::PoissonSide::zero_gradient;
  return s;
}

// The one-process operator as a full symmetric sparse matrix.
Eigen::SparseMatrix<double> full_matrix(const cfd::PressureOperator& op) {
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t k = 0; k < op.values.size(); ++k) {
    t.emplace_back(op.rows[k], op.cols[k], op.values[k]);
    if (op.rows[k] != op.cols[k]) t.emplace_back(op.cols[k], op.rows[k], op.values[k]);
  }
  Eigen::SparseMatrix<double> a(op.n, op.n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

// A smooth field x* (zero at cell 0, the pinned one of a closed domain) and b = A x*.
Eigen::VectorXd field(const cfd::Grid& g) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(g.cells()));
  for (std::size_t k = 0; k < g.nz(); ++k)
    for (std::size_t j = 0; j < g.ny(); ++j)
      for (std::size_t i = 0; i < g.nx(); ++i)
        x[static_cast<Eigen::Index>((k * g.ny() + j) * g.nx() + i)] =
            std::sin(0.3 * g.x.centre(i)) * std::cos(0.4 * g.y.centre(j)) + 0.1 * g.z.centre(k) + 0.05 * static_cast<double>(i + 2 * j);
  x[0] = 0.0;
  return x;
}

// The owned block's values of a field numbered x fastest over the whole grid.
std::vector<double> owned_part(const Eigen::VectorXd& x, const cfd::Grid& g, const parallel::OwnedBlock& b) {
  std::vector<double> out;
  out.reserve(b.cells());
  for (int k = b.begin[2]; k < b.begin[2] + b.count[2]; ++k)
    for (int j = b.begin[1]; j < b.begin[1] + b.count[1]; ++j)
      for (int i = b.begin[0]; i < b.begin[0] + b.count[0]; ++i)
        out.push_back(x[static_cast<Eigen::Index>((static_cast<std::size_t>(k) * g.ny() + static_cast<std::size_t>(j)) * g.nx() + static_cast<std::size_t>(i))]);
  return out;
}

struct Case {
  const char* name;
  bool three_d;
  std::array<cfd::BoundaryKind, 6> bc;
};

using cfd::BoundaryKind;
const Case kCases[] = {
    {"2D, inflow and outflow in x, slip in y", false, {BoundaryKind::inflow, BoundaryKind::outflow, BoundaryKind::slip, BoundaryKind::slip, BoundaryKind::slip, BoundaryKind::slip}},
    {"2D, periodic in x, closed in y (one cell pinned)", false,
     {BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::slip, BoundaryKind::slip, BoundaryKind::slip, BoundaryKind::slip}},
    {"3D, outflow at x_min and y_max, the ground", true,
     {BoundaryKind::outflow, BoundaryKind::inflow, BoundaryKind::inflow, BoundaryKind::outflow, BoundaryKind::wall, BoundaryKind::slip}},
    {"3D, periodic in y and z, outflow in x", true,
     {BoundaryKind::inflow, BoundaryKind::outflow, BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic}},
};

}  // namespace

// On every case and with every preconditioner: b = A x* with A the one-process operator; the
// distributed solve of b gives x* back to the solver's tolerance (1e-12 on the residual; the
// field to 1e-8 of its norm), on however many ranks the run has.
TEST(DistributedPoisson, SolvesTheFlowSolversOwnOperator) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.name);
    const cfd::Grid g = small_grid(c.three_d);
    const Eigen::SparseMatrix<double> a = full_matrix(cfd::pressure_operator(g, c.bc));
    const Eigen::VectorXd x = field(g), b = a * x;
    for (const char* pc : {"boomeramg", "gamg", "bjacobi"}) {
      SCOPED_TRACE(pc);
      parallel::PoissonOptions o;
      o.preconditioner = pc;
      o.relative_tolerance = 1e-12;
      parallel::DistributedPoisson solver(g, to_sides(c.bc), o, MPI_COMM_WORLD);
      std::vector<double> phi;
      const parallel::SolveReport r = solver.solve(owned_part(b, g, solver.owned()), phi);
      EXPECT_TRUE(r.converged) << r.reason;
      EXPECT_GT(r.iterations, 0);
      EXPECT_LE(r.residual, 1e-12);
      const std::vector<double> all = solver.gather(phi);
      if (rank() != 0) continue;
      ASSERT_EQ(all.size(), g.cells());
      const Eigen::Map<const Eigen::VectorXd> got(all.data(), static_cast<Eigen::Index>(all.size()));
      EXPECT_LT((got - x).norm(), 1e-8 * x.norm()) << "max error " << (got - x).cwiseAbs().maxCoeff();
    }
  }
}

// The same problem on all ranks and on rank 0 alone: equal to 1e-8 of the field. Each case on
// PETSc's decomposition and split along y (the periodic axis of the last case: its wrap crosses
// ranks).
TEST(DistributedPoisson, TheRanksGiveTheOneRankAnswer) {
  for (const Case& c : kCases)
    for (const bool along_y : {false, true}) {
    SCOPED_TRACE(c.name + std::string(along_y ? ", ranks along y" : ""));
    const cfd::Grid g = small_grid(c.three_d);
    const Eigen::VectorXd b = full_matrix(cfd::pressure_operator(g, c.bc)) * field(g);
    parallel::PoissonOptions o;
    o.relative_tolerance = 1e-12;
    if (along_y) o.ranks = {1, size(), 1};
    parallel::DistributedPoisson many(g, to_sides(c.bc), o, MPI_COMM_WORLD);
    std::vector<double> phi;
    ASSERT_TRUE(many.solve(owned_part(b, g, many.owned()), phi).converged);
    EXPECT_EQ(many.ranks(), size());
    if (size() > 1) {
      EXPECT_GT(many.halo_values(), 0);
    }
    const std::vector<double> all = many.gather(phi);
    if (rank() != 0) continue;
    parallel::PoissonOptions alone_options = o;
    alone_options.ranks = {0, 0, 0};
    parallel::DistributedPoisson one(g, to_sides(c.bc), alone_options, MPI_COMM_SELF);
    std::vector<double> alone;
    ASSERT_TRUE(one.solve(owned_part(b, g, one.owned()), alone).converged);
    EXPECT_EQ(one.halo_values(), 0);
    ASSERT_EQ(alone.size(), all.size());
    const Eigen::Map<const Eigen::VectorXd> pa(all.data(), static_cast<Eigen::Index>(all.size())), pb(alone.data(), static_cast<Eigen::Index>(alone.size()));
    EXPECT_LT((pa - pb).norm(), 1e-8 * pb.norm());
    }
}

// A decomposition that cannot be made is refused before any solve, naming why.
TEST(DistributedPoisson, ADecompositionThatDoesNotFitIsRefused) {
  const cfd::Grid g = small_grid(false);
  const std::array<BoundaryKind, 6> bc = kCases[0].bc;
  auto message = [&](const parallel::PoissonOptions& o, const cfd::Grid& grid) {
    try {
      parallel::DistributedPoisson s(grid, to_sides(bc), o, MPI_COMM_WORLD);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  parallel::PoissonOptions o;
  o.ranks = {size() + 1, 1, 0};
  EXPECT_NE(message(o, g).find("multiply to"), std::string::npos) << message(o, g);
  o.ranks = {0, 0, 0};
  o.preconditioner = "ilu-magic";
  EXPECT_NE(message(o, g).find("expected boomeramg, gamg or bjacobi"), std::string::npos);
  parallel::PoissonSides one_sided = to_sides(bc);
  one_sided[2] = parallel::PoissonSide::periodic;
  try {
    parallel::DistributedPoisson s(g, one_sided, {}, MPI_COMM_WORLD);
    FAIL() << "a periodic side without its opposite";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("axis y"), std::string::npos) << e.what();
  }
  // A periodic axis of two cells (its two neighbours one cell), an outflow z side.
  const cfd::Grid short_y = cfd::make_grid_2d(cfd::Axis::uniform(0.0, 10.0, 40), cfd::Axis::uniform(0.0, 1.0, 2));
  parallel::PoissonSides periodic_y = to_sides(bc);
  periodic_y[2] = periodic_y[3] = parallel::PoissonSide::periodic;
  try {
    parallel::DistributedPoisson s(short_y, periodic_y, {}, MPI_COMM_WORLD);
    FAIL() << "a periodic axis of 2 cells";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 cells"), std::string::npos) << e.what();
  }
  parallel::PoissonSides z_outflow = to_sides(kCases[2].bc);
  z_outflow[5] = parallel::PoissonSide::zero_value;
  EXPECT_THROW(parallel::DistributedPoisson(small_grid(true), z_outflow, {}, MPI_COMM_WORLD), std::invalid_argument);
  // A right-hand side of the wrong size on one rank: every rank throws, none hangs.
  {
    parallel::DistributedPoisson s(g, to_sides(bc), {}, MPI_COMM_WORLD);
    std::vector<double> rhs(s.owned().cells(), 1.0), phi;
    if (rank() == size() - 1) rhs.pop_back();
    EXPECT_THROW(s.solve(rhs, phi), std::invalid_argument);
  }
  if (size() > 1) {
    // One cell across y and every rank asked along it.
    const cfd::Grid thin = cfd::make_grid_2d(cfd::Axis::uniform(0.0, 10.0, 40), cfd::Axis::uniform(0.0, 1.0, 1));
    parallel::PoissonOptions along_y;
    along_y.ranks = {1, size(), 1};
    EXPECT_NE(message(along_y, thin).find("cells along y"), std::string::npos) << message(along_y, thin);
  }
}
