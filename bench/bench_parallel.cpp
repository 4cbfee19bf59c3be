// bench_parallel: the pressure Poisson solve across MPI ranks (fullorder/parallel) on the 3D
// coarse overtaking grid of the reference scenario (0.2 m cells near the cars; the axes as
// coupled::overtaking_grid_3d builds them for data/scenarios/paper_overtaking_3d.yaml: the fine
// zone x -35..5 m, y -1.425..4.275 m, z 0..1.95 m, growth 1.12 up to 1.5 m; outflow at x_min,
// inflow at x_max, the side the wind enters, the ground). Not a Google Benchmark: run under
// mpiexec, it prints one line per preconditioner from rank 0:
//   mpiexec -n N bench_parallel [--solves K] [--preconditioner NAME]...   (default: all three, 5 solves)
// and `--preconditioner separable`: the flow solver's direct solver across slabs of x (no
// iterations; cfd::SeparableSolver), the solver one rank uses today. `--flow STEPS`: whole flow
// steps across slabs of x on the same grid instead (the two sedans of data/geometry/sedan.stl
// 1 m apart at the reference run's start, the crosswind, the moving road, RNG k-epsilon), seconds
// per step of the slowest rank over STEPS steps after two, and cell updates per second.
// cells, ranks (per axis), the largest rank's halo values per exchange, CG iterations per solve,
// seconds per solve (the slowest rank's), cell updates per second (cells x solves / seconds), in
// total and per rank. The right-hand side: a smooth field plus a hashed pseudo-random part, the
// same on every decomposition.
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "overtake/cfd/flow_solver.hpp"
#include "overtake/cfd/separable_solver.hpp"
#include "overtake/parallel/distributed_poisson.hpp"
#include "overtake/mpi/communicator.hpp"

using namespace overtake;

namespace {

cfd::Grid reference_coarse_grid() {
  const double h = 0.2, ratio = 1.12, cap = 1.5, L = 5.0, H = 1.45;
  const double x0 = -35.0, x1 = 5.0, y0 = -1.425, y1 = 4.275;
  return cfd::make_grid_3d(cfd::Axis::stretched({x0 - 6.0 * L, x1 + 3.0 * L, x0, x1, h, ratio, cap}),
                           cfd::Axis::stretched({y0 - 3.0 * L, y1 + 3.0 * L, y0, y1, h, ratio, cap}),
                           cfd::Axis::stretched({0.0, 6.0 * H, 0.0, H + 0.5, h, ratio, cap}));
}

double hashed(std::uint64_t i) {
  i ^= i >> 33;
  i *= 0xff51afd7ed558ccdULL;
  i ^= i >> 33;
  i *= 0xc4ceb9fe1a85ec53ULL;
  i ^= i >> 33;
  return static_cast<double>(i % 1000003ULL) / 1000003.0 - 0.5;
}

double rhs_at(const cfd::Grid& g, int i, int j, int k) {
  const std::uint64_t c = (static_cast<std::uint64_t>(k) * g.ny() + static_cast<std::uint64_t>(j)) * g.nx() + static_cast<std::uint64_t>(i);
  const double volume = g.x.size(static_cast<std::size_t>(i)) * g.y.size(static_cast<std::size_t>(j)) * g.z.size(static_cast<std::size_t>(k));
  return volume * (std::sin(0.2 * g.x.centre(static_cast<std::size_t>(i))) * std::cos(0.3 * g.y.centre(static_cast<std::size_t>(j))) + hashed(c));
}

// The direct solver across slabs of x: seconds per solve of the slowest rank, and the values each
// rank sends its neighbours per solve (one per mode to the next rank forward, one to the previous back).
void separable_across_slabs(const cfd::Grid& g, int solves, int rank) {
  mpi::MpiCommunicator comm(MPI_COMM_WORLD);
  using B = cfd::BoundaryKind;
  const double t_setup = MPI_Wtime();
  cfd::SeparableOperators o = cfd::separable_operators(g, {B::outflow, B::inflow, B::slip, B::slip, B::wall, B::slip});
  const cfd::Slab slab = cfd::split_cells(static_cast<int>(g.nx()), comm.size(), comm.rank());
  cfd::SeparableSolver solver;
  solver.factorize(std::move(o.operators), std::move(o.sizes), o.lines_along_x, slab, &comm);
  double setup = MPI_Wtime() - t_setup;
  std::vector<double> rhs;
  for (int k = 0; k < static_cast<int>(g.nz()); ++k)
    for (int j = 0; j < static_cast<int>(g.ny()); ++j)
      for (int i = slab.begin; i < slab.end; ++i) rhs.push_back(rhs_at(g, i, j, k));
  double seconds = 0.0;
  for (int s = 0; s < solves; ++s) {
    std::vector<double> x = rhs;
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    solver.solve(x);
    seconds += MPI_Wtime() - t0;
  }
  double slowest = 0.0, slowest_setup = 0.0;
  MPI_Reduce(&seconds, &slowest, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
  MPI_Reduce(&setup, &slowest_setup, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    const long edge_values = comm.size() > 1 ? static_cast<long>(g.ny() * g.nz()) * (comm.size() > 2 ? 2 : 1) : 0;  // sent
    const double updates = static_cast<double>(g.cells()) * solves / slowest;
    std::printf("%-9s cells %zu (%zu x %zu x %zu)  ranks %d (%d x 1 x 1)  %ld values per solve to the neighbours on the largest rank (%ld bytes)  "
                "setup %.3f s  direct  %.4f s per solve  %.3g cell updates/s (%.3g per rank)\n",
                "separable", g.cells(), g.nx(), g.ny(), g.nz(), comm.size(), comm.size(), edge_values, 8 * edge_values, slowest_setup, slowest / solves, updates,
                updates / comm.size());
  }
}

// Whole flow steps across slabs of x in the reference scenario's frame: the grid moves with the
// cars' mean speed, 25 m/s, so the still air with its 10 m/s crosswind comes at (-25, 10) m/s and
// the road at -25 m/s; car 1 (20 m/s) drifts back at 5 m/s, car 2 (30 m/s) forward; RNG
// k-epsilon with its wall functions on both cars and the road, as the coupled 3D runs.
void flow_across_slabs(const cfd::Grid& g, int steps, int rank) {
  auto comm = std::make_shared<mpi::MpiCommunicator>(MPI_COMM_WORLD);
  cfd::FlowOptions o;
  o.dt = 1e-3;
  o.turbulence = cfd::Turbulence::rng_k_epsilon;
  o.freestream = Eigen::Vector2d(-25.0, 10.0);
  o.z_boundaries = {cfd::BoundaryKind::wall, cfd::BoundaryKind::slip};
  o.wall_velocity = Eigen::Vector2d(-25.0, 0.0);
  o.interface_kernel = cfd::InterfaceKernel::smooth;
  o.interface_width = 2.0;
  o.communicator = comm;
  const double t_setup = MPI_Wtime();
  cfd::FlowSolver solver(g, o);
  const cfd::Surface sedan = cfd::Surface::load_stl(std::string(OVERTAKE_SOURCE_DIR) + "/data/geometry/sedan.stl");
  for (int car = 0; car < 2; ++car) {
    cfd::BodyState s;
    s.position = Eigen::Vector2d(car == 0 ? -30.0 : -5.0, car == 0 ? 0.0 : 2.85);
    s.velocity = Eigen::Vector2d(car == 0 ? -5.0 : 5.0, 0.0);
    solver.add_body(sedan, s);
  }
  solver.initialize_uniform(o.freestream);
  for (int s = 0; s < 2; ++s) solver.step();
  const double setup = MPI_Wtime() - t_setup;
  MPI_Barrier(MPI_COMM_WORLD);
  const long values0 = comm->sent_values(), messages0 = comm->sent_messages(), collective0 = comm->collective_values(), calls0 = comm->collective_calls();
  const double t0 = MPI_Wtime();
  for (int s = 0; s < steps; ++s) solver.step();
  double seconds = MPI_Wtime() - t0, slowest = 0.0;
  MPI_Reduce(&seconds, &slowest, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
  // Per step, the largest rank's: values and messages to its neighbours, values and calls into collectives.
  long counts[4] = {comm->sent_values() - values0, comm->sent_messages() - messages0, comm->collective_values() - collective0, comm->collective_calls() - calls0};
  long largest[4] = {0, 0, 0, 0};
  MPI_Reduce(counts, largest, 4, MPI_LONG, MPI_MAX, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    const double updates = static_cast<double>(g.cells()) * steps / slowest;
    std::printf("flow      cells %zu (%zu x %zu x %zu)  ranks %d  threads per rank %d  set-up and 2 steps %.2f s  %.4f s per step  "
                "%.3g cell updates/s (%.3g per rank)  car 2 drag %.6g N  per step, largest rank: %ld values (%ld kB) in %ld messages "
                "to its neighbours, %ld values in %ld collectives\n",
                g.cells(), g.nx(), g.ny(), g.nz(), comm->size(), omp_get_max_threads(), setup, slowest / steps, updates, updates / comm->size(),
                solver.loads(1).force.x(), largest[0] / steps, 8 * largest[0] / steps / 1000, largest[1] / steps, largest[2] / steps, largest[3] / steps);
  }
}

}  // namespace

int main(int argc, char** argv) {
  parallel::Session session(argc, argv);
  int solves = 5, flow_steps = 0;
  std::vector<std::string> preconditioners;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--solves" && a + 1 < argc) solves = std::max(1, std::atoi(argv[++a]));
    else if (arg == "--preconditioner" && a + 1 < argc) preconditioners.emplace_back(argv[++a]);
    else if (arg == "--flow" && a + 1 < argc) flow_steps = std::max(1, std::atoi(argv[++a]));
  }
  if (preconditioners.empty()) preconditioners = {"boomeramg", "gamg", "bjacobi"};
  const cfd::Grid g = reference_coarse_grid();
  if (flow_steps > 0) {
    flow_across_slabs(g, flow_steps, session.rank());
    return 0;
  }
  using S = parallel::PoissonSide;
  const parallel::PoissonSides sides{S::zero_value, S::zero_gradient, S::zero_gradient, S::zero_gradient, S::zero_gradient, S::zero_gradient};
  for (const std::string& pc : preconditioners) {
    if (pc == "separable") {
      separable_across_slabs(g, solves, session.rank());
      continue;
    }
    parallel::PoissonOptions o;
    o.preconditioner = pc;
    o.relative_tolerance = 1e-8;
    const double t_setup = MPI_Wtime();
    parallel::DistributedPoisson solver(g, sides, o, MPI_COMM_WORLD);
    double setup = MPI_Wtime() - t_setup;
    const parallel::OwnedBlock& b = solver.owned();
    std::vector<double> rhs;
    rhs.reserve(b.cells());
    for (int k = b.begin[2]; k < b.begin[2] + b.count[2]; ++k)
      for (int j = b.begin[1]; j < b.begin[1] + b.count[1]; ++j)
        for (int i = b.begin[0]; i < b.begin[0] + b.count[0]; ++i) {
          const std::uint64_t c = (static_cast<std::uint64_t>(k) * g.ny() + static_cast<std::uint64_t>(j)) * g.nx() + static_cast<std::uint64_t>(i);
          const double volume = g.x.size(static_cast<std::size_t>(i)) * g.y.size(static_cast<std::size_t>(j)) * g.z.size(static_cast<std::size_t>(k));
          rhs.push_back(volume * (std::sin(0.2 * g.x.centre(static_cast<std::size_t>(i))) * std::cos(0.3 * g.y.centre(static_cast<std::size_t>(j))) + hashed(c)));
        }
    std::vector<double> phi;
    int iterations = 0;
    double seconds = 0.0;
    bool converged = true;
    for (int s = 0; s < solves; ++s) {
      MPI_Barrier(MPI_COMM_WORLD);
      const parallel::SolveReport r = solver.solve(rhs, phi);
      iterations += r.iterations;
      seconds += r.seconds;
      converged = converged && r.converged;
    }
    double slowest = 0.0, slowest_setup = 0.0;
    long halo = solver.halo_values(), largest_halo = 0;
    MPI_Reduce(&seconds, &slowest, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
    MPI_Reduce(&setup, &slowest_setup, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
    MPI_Reduce(&halo, &largest_halo, 1, MPI_LONG, MPI_MAX, 0, MPI_COMM_WORLD);
    if (session.rank() == 0) {
      const auto p = solver.ranks_per_axis();
      const double updates = static_cast<double>(g.cells()) * solves / slowest;
      std::printf("%-9s cells %zu  ranks %d (%d x %d x %d)  halo %ld values (%ld bytes) per exchange on the largest rank  "
                  "setup %.3f s  CG iterations per solve %.1f  %.4f s per solve  %.3g cell updates/s (%.3g per rank)%s\n",
                  pc.c_str(), g.cells(), solver.ranks(), p[0], p[1], p[2], largest_halo, 8 * largest_halo, slowest_setup,
                  static_cast<double>(iterations) / solves, slowest / solves, updates, updates / solver.ranks(), converged ? "" : "  NOT CONVERGED");
    }
  }
  return 0;
}
