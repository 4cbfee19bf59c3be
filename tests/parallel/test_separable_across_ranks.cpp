// The flow solver's direct pressure solver (cfd::SeparableSolver) across ranks, each a slab of x,
// against the same solver on one rank: every rank's values equal to the bit (ctest runs this binary
// on 1 and on 2 ranks: tests/parallel/CMakeLists.txt).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "overtake/cfd/separable_solver.hpp"
#include "overtake/mpi/communicator.hpp"

using namespace overtake;

namespace {

// A 1D operator as the flow solver's (area over centre gap between neighbours, symmetric) on a
// stretched axis of n cells, with a zero-value side at the high end when `dirichlet`.
struct Axis1d {
  Eigen::MatrixXd d;
  Eigen::VectorXd h;
};
Axis1d axis_1d(int n, double growth, bool dirichlet) {
  Axis1d a;
  a.h.resize(n);
  for (int i = 0; i < n; ++i) a.h[i] = 0.2 * std::pow(growth, std::abs(i - n / 3));
  a.d = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) {
    const double g = 1.0 / (0.5 * (a.h[i] + a.h[i + 1]));
    a.d(i, i) += g;
    a.d(i + 1, i + 1) += g;
    a.d(i, i + 1) -= g;
    a.d(i + 1, i) -= g;
  }
  if (dirichlet) a.d(n - 1, n - 1) += 1.0 / (0.5 * a.h[n - 1]);
  return a;
}

// A right-hand side of a smooth part and a hashed part, the same on every rank.
double rhs_at(std::size_t c) {
  std::uint64_t z = c * 0x9E3779B97F4A7C15ull + 12345u;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  const double hashed = static_cast<double>(z >> 11) / 9007199254740992.0 - 0.5;
  return std::sin(0.01 * static_cast<double>(c)) + hashed;
}

void solve_both_ways(int nx, int ny, int nz) {
  mpi::MpiCommunicator comm(MPI_COMM_WORLD);
  const bool three_d = nz > 1;
  std::vector<Eigen::MatrixXd> ops;
  std::vector<Eigen::VectorXd> sizes;
  for (const Axis1d& a : {axis_1d(nx, 1.13, true), axis_1d(ny, 1.09, false), axis_1d(nz, 1.2, false)}) {
    if (!three_d && ops.size() == 2) break;
    ops.push_back(a.d);
    sizes.push_back(a.h);
  }
  const std::size_t n = static_cast<std::size_t>(nx) * ny * nz;
  std::vector<double> whole(n);
  for (std::size_t c = 0; c < n; ++c) whole[c] = rhs_at(c);
  const std::vector<double> b = whole;
  cfd::SeparableSolver one;
  one.factorize(ops, sizes, /*lines_along_x=*/true);
  one.solve(whole);

  // The one-rank solution solves the system: K x = b (K = D_x M_y M_z + M_x D_y M_z + M_x M_y D_z).
  double residual = 0.0, norm = 0.0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const auto at = [&](int ii, int jj, int kk) { return whole[(static_cast<std::size_t>(kk) * ny + jj) * nx + ii]; };
        const double mz = three_d ? sizes[2][k] : 1.0;
        double r = 0.0;
        for (int q = std::max(0, i - 1); q <= std::min(nx - 1, i + 1); ++q) r += ops[0](i, q) * sizes[1][j] * mz * at(q, j, k);
        for (int q = std::max(0, j - 1); q <= std::min(ny - 1, j + 1); ++q) r += sizes[0][i] * ops[1](j, q) * mz * at(i, q, k);
        if (three_d)
          for (int q = std::max(0, k - 1); q <= std::min(nz - 1, k + 1); ++q) r += sizes[0][i] * sizes[1][j] * ops[2](k, q) * at(i, j, q);
        const double bc = b[(static_cast<std::size_t>(k) * ny + j) * nx + i];
        residual += (r - bc) * (r - bc);
        norm += bc * bc;
      }
  EXPECT_LT(std::sqrt(residual / norm), 1e-10);

  const cfd::Slab slab = cfd::split_cells(nx, comm.size(), comm.rank());
  cfd::SeparableSolver part;
  part.factorize(ops, sizes, true, slab, &comm);
  std::vector<double> mine(static_cast<std::size_t>(slab.cells()) * ny * nz);
  const auto local = [&](int i, int j, int k) { return (static_cast<std::size_t>(k) * ny + j) * slab.cells() + (i - slab.begin); };
  const auto global = [&](int i, int j, int k) { return (static_cast<std::size_t>(k) * ny + j) * nx + i; };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = slab.begin; i < slab.end; ++i) mine[local(i, j, k)] = b[global(i, j, k)];
  for (int repeat = 0; repeat < 2; ++repeat) {  // a second solve reuses the set-up
    std::vector<double> x = mine;
    part.solve(x);
    long differ = 0;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = slab.begin; i < slab.end; ++i)
          if (std::memcmp(&x[local(i, j, k)], &whole[global(i, j, k)], sizeof(double)) != 0) ++differ;
    EXPECT_EQ(differ, 0) << "rank " << comm.rank() << " of " << comm.size() << ": values that differ from the one-rank solution's";
  }
}

}  // namespace

TEST(SeparableAcrossRanks, EachRankHoldsItsSlabOfTheOneRankSolutionBitForBit2D) { solve_both_ways(37, 23, 1); }

TEST(SeparableAcrossRanks, EachRankHoldsItsSlabOfTheOneRankSolutionBitForBit3D) { solve_both_ways(29, 17, 11); }

TEST(SeparableAcrossRanks, ASlabWithoutItsRanksOrAPeriodicXIsRefused) {
  mpi::MpiCommunicator comm(MPI_COMM_WORLD);
  const Axis1d x = axis_1d(12, 1.1, true), y = axis_1d(8, 1.1, false);
  cfd::SeparableSolver s;
  EXPECT_THROW(s.factorize({x.d, y.d}, {x.h, y.h}, true, cfd::Slab{0, 6}, nullptr), std::invalid_argument);
  if (comm.size() > 1) {
    EXPECT_THROW(s.factorize({x.d, y.d}, {x.h, y.h}, false, cfd::split_cells(12, comm.size(), comm.rank()), &comm), std::invalid_argument);
  }
}
